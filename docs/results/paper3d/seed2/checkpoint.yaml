lrwalk_checkpoint: 1
config_hash: 906b25616ffd4258
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 248
generation: 248
evaluations: 37200
generation_rows: 248
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177, 65.729996595543, 66.79296898490274, 66.71304725683002]
previous_elite_fitness: []
elite_generation: [198, 199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247]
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
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.1464426577394184, stance_knee: 0.9846014969205953, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.8368496813821, kd: 1.1067787076219864}
      inter_leg: {kp: 28.020161849996114, kd: 0.2519623312487574}
      stance_knee: {kp: 39.63967143401343, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.659532038289155, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.61824929978226, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.060375225811650814, dphi_b: -0.11585754170661933, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.09702548184006551, bias: -0.2186241739255215}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.05955315167594303, phi_k_st: 0.03377995803108643, phi_k_sw: -0.03569346209701401, phi_a_st: 0.02218281029516826, dphi_il: -0.2484064150296961, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13941888090795768, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.08990366631923069, dphi_k_sw: -0.021210433771672872, bias: -0.07648081573015898}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.0764129814020275, phi_a_st: 0.17358487098020806, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.04488848231675763, dphi_il: 0.07514967289791359, dphi_k_st: -0.15276141788084052, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.04391936175343184, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.050384563136699284, bias: -0.01677949741214235}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.06504661747842035, phi_roll: -0.014670737550546903, phi_yaw: -0.06821076977408778, phi_add: 0.05630244727349569, dphi_roll: 0.30263496066903595, dphi_yaw: 0.051463857398215185, dphi_add: 0.04952287973470605, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9180514619361264, inter_leg: 1.1071975365216016, stance_knee: 1.003457628814502, swing_knee: 1.055641325645316, stance_ankle: 1.0014508221525893, swing_ankle: 0.9887677292686617, hip_adduction: 1.0241795623472405}
    pd_gains:
      upper_body: {kp: 36.85046194597873, kd: 1.086034841456868}
      inter_leg: {kp: 28.081847327524436, kd: 0.2608377805687156}
      stance_knee: {kp: 39.63823912368926, kd: 1.2980811596590673}
      swing_knee: {kp: 2.676866764083952, kd: 0.07956122340698696}
      stance_ankle: {kp: 34.45513097901048, kd: 0.4562197002831371}
      swing_ankle: {kp: 6.691439635693159, kd: 0.42427637937102947}
      hip_adduction: {kp: 15.563249238044573, kd: 1.1043906547326006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15900553759725677, phi_a_st: 0.09466599028994747, dphi_b: -0.12091506061867996, dphi_k_st: 0.0664344604698675, dphi_k_sw: 0.10363623320781241, dphi_a_st: -0.07822304528809138, bias: -0.2335553086359455}
      inter_leg: {phi_t_st: 0.17403157478252054, phi_il: 0.04490513432667066, phi_k_st: 0.036998740070504216, phi_k_sw: -0.0645979470136022, phi_a_st: 0.037860356761616434, dphi_il: -0.21836772342145933, bias: 0.7349352111583153}
      stance_knee: {phi_k_st: -0.1379975738745811, dphi_k_st: 0.0187984760462249, bias: 0.11474145933661234}
      swing_knee: {phi_k_sw: 0.07825789217687475, dphi_k_sw: -0.015832729198231296, bias: -0.08873517237203708}
      stance_ankle: {phi_b: -0.0023113457376060173, phi_k_st: -0.07343498301663492, phi_a_st: 0.1602483412733389, phi_a_sw: 0.12244422351433672, dphi_t_st: 0.025066607670149826, dphi_il: 0.05853786059876633, dphi_k_st: -0.16065453130625174, dphi_a_st: 0.007340943032820975, dphi_a_sw: 0.05278379152739532, bias: -0.40927615070411105}
      swing_ankle: {phi_a_sw: -0.059018174811390094, dphi_a_sw: 0.058273421278462786, bias: -0.05532982943855574}
      hip_adduction: {phi_a_st: 0.0740699398953241, dphi_a_st: 0.1263242128780756, phi_roll: -0.0028347762196892024, phi_yaw: -0.0895725999540117, phi_add: 0.10437367028186778, dphi_roll: 0.32254433445516995, dphi_yaw: 0.07078996614509041, dphi_add: 0.053455662483269474, bias: 0.16200979861713594}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380926308306229, inter_leg: 1.1400394123418198, stance_knee: 0.9987326692034945, swing_knee: 1.0578507831097328, stance_ankle: 0.9669061501442059, swing_ankle: 0.9526558993382105, hip_adduction: 0.9935106885255321}
    pd_gains:
      upper_body: {kp: 36.828836338519466, kd: 1.097153960886943}
      inter_leg: {kp: 28.015862077914875, kd: 0.25324527187220697}
      stance_knee: {kp: 39.63425049681516, kd: 1.2639469351646069}
      swing_knee: {kp: 2.685026878149958, kd: 0.06372495810770908}
      stance_ankle: {kp: 34.43027040887671, kd: 0.461929946879744}
      swing_ankle: {kp: 6.6634627183186925, kd: 0.44426863821359003}
      hip_adduction: {kp: 15.574690091917434, kd: 1.106182734482918}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1348294236609869, phi_a_st: 0.06079978462677584, dphi_b: -0.12468642404649835, dphi_k_st: 0.05184690993982025, dphi_k_sw: 0.1039565737031007, dphi_a_st: -0.09585208980005779, bias: -0.22806463785764092}
      inter_leg: {phi_t_st: 0.1382852326980242, phi_il: 0.05789969358555644, phi_k_st: 0.04414894794403447, phi_k_sw: -0.041938721075163755, phi_a_st: 0.031218583126710716, dphi_il: -0.2558365005076587, bias: 0.7070485119502387}
      stance_knee: {phi_k_st: -0.11105546430571363, dphi_k_st: -0.0034541908666215703, bias: 0.1250728327212156}
      swing_knee: {phi_k_sw: 0.09577357225893553, dphi_k_sw: -0.02115668227493972, bias: -0.12674128643077318}
      stance_ankle: {phi_b: -0.009579219568091707, phi_k_st: -0.04788396339842882, phi_a_st: 0.1690198329525947, phi_a_sw: 0.14362268553588006, dphi_t_st: 0.031021541415216285, dphi_il: 0.08342744589637724, dphi_k_st: -0.15505875206753977, dphi_a_st: 0.011705026456780338, dphi_a_sw: 0.04727106521094429, bias: -0.4017900116735311}
      swing_ankle: {phi_a_sw: -0.04299654427576996, dphi_a_sw: 0.04196463898681942, bias: -0.03446683681721954}
      hip_adduction: {phi_a_st: 0.0762419384606758, dphi_a_st: 0.06214758695611264, phi_roll: -0.020176413433343983, phi_yaw: -0.07158096866125586, phi_add: 0.07147145215869545, dphi_roll: 0.2781175725370223, dphi_yaw: 0.06938496201705076, dphi_add: 0.06588560033872189, bias: 0.17365101390001197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9120563262865397, inter_leg: 1.1378304487539148, stance_knee: 1.0275393511191333, swing_knee: 1.0437210457482768, stance_ankle: 1.0189170518128545, swing_ankle: 0.997128923745684, hip_adduction: 1.0380241160885209}
    pd_gains:
      upper_body: {kp: 36.8529917591785, kd: 1.1073340195371024}
      inter_leg: {kp: 28.090686916083918, kd: 0.25563124110271956}
      stance_knee: {kp: 39.60819747812083, kd: 1.271176730444591}
      swing_knee: {kp: 2.6883692469500793, kd: 0.08696802155938987}
      stance_ankle: {kp: 34.44319563990227, kd: 0.4565605407200614}
      swing_ankle: {kp: 6.699249632447452, kd: 0.4344897953814787}
      hip_adduction: {kp: 15.617789019345096, kd: 1.0788139698751635}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12295697511418725, phi_a_st: 0.06234017858241817, dphi_b: -0.12001261822908653, dphi_k_st: 0.05066575559226924, dphi_k_sw: 0.10133636543335361, dphi_a_st: -0.0658015022079695, bias: -0.22659852400720074}
      inter_leg: {phi_t_st: 0.13674064196247582, phi_il: 0.05946692475637008, phi_k_st: 0.0415255837103091, phi_k_sw: -0.04772130152795884, phi_a_st: 0.01335541398975644, dphi_il: -0.24707277954456525, bias: 0.7114639798773761}
      stance_knee: {phi_k_st: -0.1380230097063428, dphi_k_st: 0.06332272431093354, bias: 0.11743766047611179}
      swing_knee: {phi_k_sw: 0.0885198315354461, dphi_k_sw: -0.009608890082521596, bias: -0.08520054003195866}
      stance_ankle: {phi_b: -0.016105912364960825, phi_k_st: -0.04923466492667256, phi_a_st: 0.18249037378992256, phi_a_sw: 0.14242650923498307, dphi_t_st: 0.022379144910377877, dphi_il: 0.09789457988713317, dphi_k_st: -0.15772785539929124, dphi_a_st: -0.0025957437576887643, dphi_a_sw: 0.04100798839938933, bias: -0.40184841590112796}
      swing_ankle: {phi_a_sw: -0.03395800045328548, dphi_a_sw: 0.019894876674327742, bias: -0.01532890038916906}
      hip_adduction: {phi_a_st: 0.07693381945112171, dphi_a_st: 0.06352880860594239, phi_roll: -0.031266982247558785, phi_yaw: -0.10113997859770296, phi_add: 0.06296796662597812, dphi_roll: 0.31052470534076027, dphi_yaw: 0.05618980837168087, dphi_add: 0.0631482475282458, bias: 0.16518802522067494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9637425738671049, inter_leg: 1.1220171274233208, stance_knee: 1.0135265878079207, swing_knee: 1.055852382345905, stance_ankle: 0.9900434581233784, swing_ankle: 0.9902415053241144, hip_adduction: 1.0096946225324572}
    pd_gains:
      upper_body: {kp: 36.84311453581997, kd: 1.0768913682522425}
      inter_leg: {kp: 28.08416749843312, kd: 0.24194647603200903}
      stance_knee: {kp: 39.57738763698198, kd: 1.2719573590386146}
      swing_knee: {kp: 2.674608166319651, kd: 0.0654713459071029}
      stance_ankle: {kp: 34.44135478416066, kd: 0.43580037181229386}
      swing_ankle: {kp: 6.701724681163836, kd: 0.42920433070600483}
      hip_adduction: {kp: 15.564231569232751, kd: 1.0680727172679272}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14634237700036712, phi_a_st: 0.07736438150877065, dphi_b: -0.13221462774942677, dphi_k_st: 0.06445424319509974, dphi_k_sw: 0.09112748723321583, dphi_a_st: -0.04528346676050779, bias: -0.2111284959547419}
      inter_leg: {phi_t_st: 0.14867702378532557, phi_il: 0.07840816118222023, phi_k_st: 0.009285918094745386, phi_k_sw: -0.057637941869428846, phi_a_st: 0.024446762538201754, dphi_il: -0.2454400506427194, bias: 0.7282328608204293}
      stance_knee: {phi_k_st: -0.133842940617593, dphi_k_st: 0.023206154808289182, bias: 0.10537294518437323}
      swing_knee: {phi_k_sw: 0.091218494637661, dphi_k_sw: -0.04529164392631994, bias: -0.09951117524549012}
      stance_ankle: {phi_b: -0.04962916741113352, phi_k_st: -0.048206614038704444, phi_a_st: 0.15280506710344668, phi_a_sw: 0.10725664709953106, dphi_t_st: 0.0259318487523246, dphi_il: 0.07092899464368728, dphi_k_st: -0.17873413256105547, dphi_a_st: -0.01613675767564487, dphi_a_sw: 0.03889962140052995, bias: -0.3910598655414128}
      swing_ankle: {phi_a_sw: -0.03818176417725869, dphi_a_sw: 0.03664584226728634, bias: -0.01798051321541049}
      hip_adduction: {phi_a_st: 0.0656884030495561, dphi_a_st: 0.034767075827651976, phi_roll: -0.032496246489588904, phi_yaw: -0.08895327565358, phi_add: 0.05071947011027805, dphi_roll: 0.28315805638012753, dphi_yaw: 0.07130574119812837, dphi_add: 0.05970300754822549, bias: 0.1800854498631323}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1464426577394184, stance_knee: 1.0321246099559294, swing_knee: 1.0533777739500834, stance_ankle: 1.0177753426182787, swing_ankle: 0.9955464321575326, hip_adduction: 1.017132848559291}
    pd_gains:
      upper_body: {kp: 36.84908018116064, kd: 1.0698544842578697}
      inter_leg: {kp: 28.022581509863155, kd: 0.24194402376570456}
      stance_knee: {kp: 39.60929627694562, kd: 1.2832084967567912}
      swing_knee: {kp: 2.683837321990836, kd: 0.08157582586153207}
      stance_ankle: {kp: 34.442458006025944, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.659532038289155, kd: 0.4425994970458481}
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
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.07228632803139164, dphi_b: -0.12481712324241878, dphi_k_st: 0.04944199788836265, dphi_k_sw: 0.10538698741239862, dphi_a_st: -0.09702548184006551, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.13108494576263469, phi_il: 0.0586388005829532, phi_k_st: 0.010963860555329084, phi_k_sw: -0.03569346209701401, phi_a_st: 0.02218281029516826, dphi_il: -0.235257624100736, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.021210433771672872, bias: -0.07648081573015898}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.048696965550851797, phi_a_st: 0.17657058895186506, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.03262637944526825, dphi_il: 0.07601622355052923, dphi_k_st: -0.15276141788084052, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.040741925911637174, bias: -0.40205311590190096}
      swing_ankle: {phi_a_sw: -0.05331982898100244, dphi_a_sw: 0.023432669824138167, bias: -0.01677949741214235}
      hip_adduction: {phi_a_st: 0.06955016275816527, dphi_a_st: 0.055663798871901926, phi_roll: -0.03470309161143094, phi_yaw: -0.09645509498792605, phi_add: 0.038982541154307035, dphi_roll: 0.30153284445930817, dphi_yaw: 0.06311101089607307, dphi_add: 0.059632571537896466, bias: 0.16465159109288494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9632972789490344, inter_leg: 1.1025870392341632, stance_knee: 0.9838092783958785, swing_knee: 1.0550106271993283, stance_ankle: 0.9707217221083121, swing_ankle: 0.9718449263583583, hip_adduction: 1.0149008932349566}
    pd_gains:
      upper_body: {kp: 36.82379400215947, kd: 1.0673312999603424}
      inter_leg: {kp: 28.08824030577143, kd: 0.28059406630578654}
      stance_knee: {kp: 39.64876697769467, kd: 1.3003504042209764}
      swing_knee: {kp: 2.689277833996817, kd: 0.06731536206239512}
      stance_ankle: {kp: 34.39183813405401, kd: 0.4316081652527092}
      swing_ankle: {kp: 6.707715911505037, kd: 0.4534990141617149}
      hip_adduction: {kp: 15.578050582461175, kd: 1.0995878525480987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16138202182430983, phi_a_st: 0.09124460267623612, dphi_b: -0.13799377634790708, dphi_k_st: 0.08281930345619111, dphi_k_sw: 0.10786615306280899, dphi_a_st: -0.09178331389700556, bias: -0.22773941035197118}
      inter_leg: {phi_t_st: 0.15189095084115367, phi_il: 0.06494467781968843, phi_k_st: 0.0367104107990274, phi_k_sw: -0.06871803951640669, phi_a_st: 0.0043432654747633205, dphi_il: -0.25009628813693435, bias: 0.7191973348061336}
      stance_knee: {phi_k_st: -0.12421367655660634, dphi_k_st: 0.040048753389589374, bias: 0.10709143909371727}
      swing_knee: {phi_k_sw: 0.09119919892338767, dphi_k_sw: -0.07479793730356037, bias: -0.07702584141639117}
      stance_ankle: {phi_b: -0.03174092171025456, phi_k_st: -0.052330980943433, phi_a_st: 0.19386882532365732, phi_a_sw: 0.12541991512395578, dphi_t_st: 0.023446400994101974, dphi_il: 0.05592723104820664, dphi_k_st: -0.1682881767711603, dphi_a_st: 0.0011257684932036698, dphi_a_sw: 0.04656718276227411, bias: -0.41214229333615426}
      swing_ankle: {phi_a_sw: -0.04766075507604527, dphi_a_sw: 0.04994597891429792, bias: -0.016484708176809675}
      hip_adduction: {phi_a_st: 0.05378843415724779, dphi_a_st: 0.11731415235778091, phi_roll: -0.0024401437742340368, phi_yaw: -0.09344227820045374, phi_add: 0.11908038202138356, dphi_roll: 0.3050166519426276, dphi_yaw: 0.06923951881869367, dphi_add: 0.06251328115708446, bias: 0.1707363159303827}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9076335831576287, inter_leg: 1.099460804844793, stance_knee: 0.9857636789265039, swing_knee: 1.074021495655038, stance_ankle: 0.9791879985566808, swing_ankle: 0.9883523752772153, hip_adduction: 0.9992810176710277}
    pd_gains:
      upper_body: {kp: 36.85196741393516, kd: 1.0887254886595252}
      inter_leg: {kp: 28.073464736729754, kd: 0.2553326187271508}
      stance_knee: {kp: 39.65693003593598, kd: 1.2958519342383377}
      swing_knee: {kp: 2.677615799164369, kd: 0.06930832229433488}
      stance_ankle: {kp: 34.4283845867802, kd: 0.42597460805837}
      swing_ankle: {kp: 6.709605703763793, kd: 0.42673557404503126}
      hip_adduction: {kp: 15.562546020134272, kd: 1.1123681787972433}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15184176646664987, phi_a_st: 0.09561923014663522, dphi_b: -0.15970628998649133, dphi_k_st: 0.07548486436781857, dphi_k_sw: 0.10602265749195175, dphi_a_st: -0.05815368755311655, bias: -0.23728815799642594}
      inter_leg: {phi_t_st: 0.1361359754305139, phi_il: 0.06138638424344753, phi_k_st: 0.022753236014652244, phi_k_sw: -0.07498751047692377, phi_a_st: 0.013130077967195819, dphi_il: -0.2673611925367822, bias: 0.7133679820116731}
      stance_knee: {phi_k_st: -0.13819007900812794, dphi_k_st: 0.040089941772974466, bias: 0.08047666498640688}
      swing_knee: {phi_k_sw: 0.08402199676574323, dphi_k_sw: -0.08062659694790095, bias: -0.09118588078690532}
      stance_ankle: {phi_b: -0.028698913727831392, phi_k_st: -0.050649739094814045, phi_a_st: 0.13922000953275254, phi_a_sw: 0.12138577027319339, dphi_t_st: 0.033568408489100254, dphi_il: 0.06486697641846288, dphi_k_st: -0.1535750123688789, dphi_a_st: -0.02390793789887864, dphi_a_sw: 0.022955412631022444, bias: -0.4103684860922925}
      swing_ankle: {phi_a_sw: -0.11812658858392355, dphi_a_sw: 0.04630754472034172, bias: -0.023244289206802236}
      hip_adduction: {phi_a_st: 0.06613545063543837, dphi_a_st: 0.0327250592190894, phi_roll: -0.04160382678304811, phi_yaw: -0.09027245734245411, phi_add: 0.09067536134117608, dphi_roll: 0.25043766852172816, dphi_yaw: 0.0516404313094794, dphi_add: 0.04081147205595183, bias: 0.1914237758731674}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9548891097086541, inter_leg: 1.1558609210689244, stance_knee: 0.9931230772247265, swing_knee: 1.0650509694977068, stance_ankle: 0.9764523117874498, swing_ankle: 0.9870501946384801, hip_adduction: 0.9988175413711821}
    pd_gains:
      upper_body: {kp: 36.82926110093813, kd: 1.1017971635021506}
      inter_leg: {kp: 28.08652219329698, kd: 0.25197211216279564}
      stance_knee: {kp: 39.65451611811704, kd: 1.2772600584273162}
      swing_knee: {kp: 2.7196683423700967, kd: 0.08299057283006483}
      stance_ankle: {kp: 34.43700085645309, kd: 0.43133876869838944}
      swing_ankle: {kp: 6.671181106675986, kd: 0.4114422209427542}
      hip_adduction: {kp: 15.564050189102547, kd: 1.1010554570177957}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15057536542743682, phi_a_st: 0.09573219706003867, dphi_b: -0.14262195832049798, dphi_k_st: 0.08488972877331998, dphi_k_sw: 0.07850738799207886, dphi_a_st: -0.09420565915523317, bias: -0.23718783305949126}
      inter_leg: {phi_t_st: 0.1561260377540623, phi_il: 0.05067800565612292, phi_k_st: 0.03119966832728634, phi_k_sw: -0.06292740058545547, phi_a_st: 0.0388119393797307, dphi_il: -0.2630226579649255, bias: 0.7363191119485052}
      stance_knee: {phi_k_st: -0.12811242638470421, dphi_k_st: 0.027355588495073087, bias: 0.08509277452372131}
      swing_knee: {phi_k_sw: 0.093110647223542, dphi_k_sw: -0.02372178707134462, bias: -0.08227575877603065}
      stance_ankle: {phi_b: -0.01681658886973633, phi_k_st: -0.059963575367631826, phi_a_st: 0.17141549336728898, phi_a_sw: 0.1384831272476602, dphi_t_st: 0.03822468066783512, dphi_il: 0.06754088371810107, dphi_k_st: -0.16510759996726707, dphi_a_st: -0.012244049897586585, dphi_a_sw: 0.03818224115412578, bias: -0.4134568765198287}
      swing_ankle: {phi_a_sw: -0.04114114563646565, dphi_a_sw: 0.027328328838866107, bias: -0.002352040827574076}
      hip_adduction: {phi_a_st: 0.06226731805590886, dphi_a_st: 0.07246633095872282, phi_roll: -0.018282431980422217, phi_yaw: -0.07375521529150526, phi_add: 0.09633246876997001, dphi_roll: 0.291196250790245, dphi_yaw: 0.05640522945902931, dphi_add: 0.04462274552835693, bias: 0.19739808941409412}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9259698602927611, inter_leg: 1.0976742887589532, stance_knee: 0.979806140540487, swing_knee: 1.0654657371202394, stance_ankle: 0.9933676080776837, swing_ankle: 0.9756758040456768, hip_adduction: 1.0134886016831623}
    pd_gains:
      upper_body: {kp: 36.86653043527813, kd: 1.0888394809105888}
      inter_leg: {kp: 28.08632745026488, kd: 0.2617083441975693}
      stance_knee: {kp: 39.64050259858006, kd: 1.2985796264956146}
      swing_knee: {kp: 2.6820043690601154, kd: 0.06618204114291212}
      stance_ankle: {kp: 34.43621472220998, kd: 0.45549079906814527}
      swing_ankle: {kp: 6.687380367427146, kd: 0.41443549340012215}
      hip_adduction: {kp: 15.576862515192353, kd: 1.1032728584088145}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15358537654554485, phi_a_st: 0.0898977226674901, dphi_b: -0.1499122800215843, dphi_k_st: 0.06700092251801919, dphi_k_sw: 0.09649773397742735, dphi_a_st: -0.1027276997184912, bias: -0.23310547254373065}
      inter_leg: {phi_t_st: 0.14909973475882737, phi_il: 0.04351802468042699, phi_k_st: 0.02441534982959711, phi_k_sw: -0.06880269746485458, phi_a_st: 0.014868581308641408, dphi_il: -0.25535246323820526, bias: 0.7295914616658037}
      stance_knee: {phi_k_st: -0.10314953429880412, dphi_k_st: 0.021363229521097246, bias: 0.13455180966051755}
      swing_knee: {phi_k_sw: 0.08673881991907931, dphi_k_sw: -0.06930798175049599, bias: -0.07493060307380021}
      stance_ankle: {phi_b: -0.026023660000142796, phi_k_st: -0.05993555939704008, phi_a_st: 0.14404269992441704, phi_a_sw: 0.12751107976972476, dphi_t_st: 0.029067768728929425, dphi_il: 0.05993885088063033, dphi_k_st: -0.15975892429075628, dphi_a_st: -0.005154722118713133, dphi_a_sw: 0.04678353154972735, bias: -0.4153343220114246}
      swing_ankle: {phi_a_sw: -0.038262174579402564, dphi_a_sw: 0.06797235762995868, bias: -0.02677717229610876}
      hip_adduction: {phi_a_st: 0.08167360729562445, dphi_a_st: 0.09251460735050478, phi_roll: -0.003923599289763062, phi_yaw: -0.04872649560894392, phi_add: 0.05306466406785025, dphi_roll: 0.2689681895502608, dphi_yaw: 0.0713375156467618, dphi_add: 0.04330097401252791, bias: 0.16613615241400057}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.963073278949455, inter_leg: 1.10958092125434, stance_knee: 0.9908140279433707, swing_knee: 1.0466327829612847, stance_ankle: 0.9658054044914459, swing_ankle: 0.9751958952998218, hip_adduction: 0.9969641852830726}
    pd_gains:
      upper_body: {kp: 36.83385106926241, kd: 1.0905338728316971}
      inter_leg: {kp: 28.08396040769489, kd: 0.25849353481094894}
      stance_knee: {kp: 39.617296059124264, kd: 1.29846437007733}
      swing_knee: {kp: 2.679531250338392, kd: 0.07230403703879866}
      stance_ankle: {kp: 34.44166788016759, kd: 0.4553866414179189}
      swing_ankle: {kp: 6.692102380314312, kd: 0.46782522141645094}
      hip_adduction: {kp: 15.564572564724033, kd: 1.077314760615134}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16623528946260452, phi_a_st: 0.09246232236365487, dphi_b: -0.1473559515947618, dphi_k_st: 0.07424598761656778, dphi_k_sw: 0.1008885064513697, dphi_a_st: -0.06876400814196164, bias: -0.23121611314619975}
      inter_leg: {phi_t_st: 0.16270091474587625, phi_il: 0.0722947983117477, phi_k_st: 0.016273331428056006, phi_k_sw: -0.06771642530406458, phi_a_st: 0.0012280887742581582, dphi_il: -0.24299926553224663, bias: 0.730909600959499}
      stance_knee: {phi_k_st: -0.12193905478434765, dphi_k_st: 0.05532024413613363, bias: 0.14427748262941142}
      swing_knee: {phi_k_sw: 0.09304102941877378, dphi_k_sw: -0.076743821185837, bias: -0.09565046466402971}
      stance_ankle: {phi_b: 0.007089082637042124, phi_k_st: -0.06961461966273054, phi_a_st: 0.15642521973841786, phi_a_sw: 0.14032407867319233, dphi_t_st: 0.04067364663518615, dphi_il: 0.05565487765703604, dphi_k_st: -0.1515655571282852, dphi_a_st: -0.0040131846677102356, dphi_a_sw: 0.0588827320230285, bias: -0.4000567606708788}
      swing_ankle: {phi_a_sw: -0.04780410045851197, dphi_a_sw: 0.05744909157839991, bias: -0.020967774985340106}
      hip_adduction: {phi_a_st: 0.035290737583367995, dphi_a_st: 0.12064651491342192, phi_roll: -0.006091568654737886, phi_yaw: -0.0820755325569562, phi_add: 0.07715649780404885, dphi_roll: 0.2947097773308737, dphi_yaw: 0.06818578981657505, dphi_add: 0.017562035799521748, bias: 0.1933155186099179}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396548149959798, inter_leg: 1.1472841249598302, stance_knee: 1.0043925201640234, swing_knee: 1.054254703019976, stance_ankle: 1.0167567473988754, swing_ankle: 0.9794025760236058, hip_adduction: 1.01348973743254}
    pd_gains:
      upper_body: {kp: 36.82741650708587, kd: 1.0990825732409069}
      inter_leg: {kp: 28.027263337964023, kd: 0.24528765501495917}
      stance_knee: {kp: 39.638678936957234, kd: 1.2975730519472866}
      swing_knee: {kp: 2.6654113259051493, kd: 0.06677731550990572}
      stance_ankle: {kp: 34.432968858344225, kd: 0.42975448383997206}
      swing_ankle: {kp: 6.659996261405135, kd: 0.4588504406665206}
      hip_adduction: {kp: 15.619461038889192, kd: 1.0978156434893243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12016295181632389, phi_a_st: 0.05971970108821039, dphi_b: -0.11178143511653864, dphi_k_st: 0.041605654892599445, dphi_k_sw: 0.09955696401163662, dphi_a_st: -0.09663199838349332, bias: -0.2380730129494181}
      inter_leg: {phi_t_st: 0.15245868249729866, phi_il: 0.05864580948599974, phi_k_st: 0.041179955551597355, phi_k_sw: -0.04513911076214365, phi_a_st: 0.013298390242773628, dphi_il: -0.25027275271859595, bias: 0.7173032385114194}
      stance_knee: {phi_k_st: -0.1366292994600076, dphi_k_st: 0.018906354397100807, bias: 0.1294824689637309}
      swing_knee: {phi_k_sw: 0.09369653790212486, dphi_k_sw: -0.009951299066531265, bias: -0.1279825166141697}
      stance_ankle: {phi_b: -0.002571410573346141, phi_k_st: -0.07594047913763369, phi_a_st: 0.1759843519724311, phi_a_sw: 0.12226818854458404, dphi_t_st: 0.023151487896745274, dphi_il: 0.06516075453209749, dphi_k_st: -0.1596138203994958, dphi_a_st: 0.012971026159947201, dphi_a_sw: 0.035885967958893136, bias: -0.4040674595886747}
      swing_ankle: {phi_a_sw: -0.11048550159833034, dphi_a_sw: 0.04756570879314223, bias: -0.019058283250416877}
      hip_adduction: {phi_a_st: 0.06569926407571945, dphi_a_st: 0.0648205455601897, phi_roll: -0.011304003861202325, phi_yaw: -0.06681281042352803, phi_add: 0.058699131731218, dphi_roll: 0.2936366736360583, dphi_yaw: 0.05045740213099254, dphi_add: 0.0722169355128538, bias: 0.14650779169011532}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518994793825644, inter_leg: 1.1123227494306076, stance_knee: 0.9890803782213923, swing_knee: 1.060770927258936, stance_ankle: 0.9605000958001945, swing_ankle: 0.9722858895682526, hip_adduction: 1.0326418237534083}
    pd_gains:
      upper_body: {kp: 36.825427619162, kd: 1.0716308803762542}
      inter_leg: {kp: 28.08582270871108, kd: 0.26245368042399725}
      stance_knee: {kp: 39.6466998392795, kd: 1.2873682527488026}
      swing_knee: {kp: 2.6938473312996716, kd: 0.06126327876077477}
      stance_ankle: {kp: 34.44486444953888, kd: 0.4730618500723587}
      swing_ankle: {kp: 6.681644419560173, kd: 0.4200024842370547}
      hip_adduction: {kp: 15.56888787066114, kd: 1.1102739750131587}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1503460173696135, phi_a_st: 0.10022702014853042, dphi_b: -0.14744382927225058, dphi_k_st: 0.10115698381713534, dphi_k_sw: 0.11306796012300824, dphi_a_st: -0.08536766241574327, bias: -0.23779359060565722}
      inter_leg: {phi_t_st: 0.15396473725920715, phi_il: 0.07466604772386493, phi_k_st: 0.019697283157581395, phi_k_sw: -0.06682591401492376, phi_a_st: 0.007404809040445552, dphi_il: -0.24070054235615868, bias: 0.7241420651757685}
      stance_knee: {phi_k_st: -0.12927114777121768, dphi_k_st: 0.06738574826619798, bias: 0.15491310789690615}
      swing_knee: {phi_k_sw: 0.10410709951571084, dphi_k_sw: -0.07298930699238511, bias: -0.07225885184384148}
      stance_ankle: {phi_b: -0.029848657646570107, phi_k_st: -0.07016374762581701, phi_a_st: 0.16856381563692674, phi_a_sw: 0.15120375247399823, dphi_t_st: 0.043276233981876945, dphi_il: 0.058169735457070125, dphi_k_st: -0.16659352717121542, dphi_a_st: 0.007551296872279102, dphi_a_sw: 0.055927433642435694, bias: -0.4052729676899758}
      swing_ankle: {phi_a_sw: -0.052283448318978916, dphi_a_sw: 0.027180897311011254, bias: -0.05431042355997797}
      hip_adduction: {phi_a_st: 0.07726588169192171, dphi_a_st: 0.12624367755197732, phi_roll: -0.03763221783260276, phi_yaw: -0.07964068215238894, phi_add: 0.1088814517860898, dphi_roll: 0.31346682113500296, dphi_yaw: 0.0663172973479249, dphi_add: 0.04627292336983415, bias: 0.17130936888054685}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9187867435794161, inter_leg: 1.1434750313141622, stance_knee: 0.9884187419350089, swing_knee: 1.0204855727352915, stance_ankle: 0.9963857781896499, swing_ankle: 0.9928437888215771, hip_adduction: 1.0738748996127734}
    pd_gains:
      upper_body: {kp: 36.85148758281741, kd: 1.0780988153783138}
      inter_leg: {kp: 28.08477772603785, kd: 0.23990699881984706}
      stance_knee: {kp: 39.58404103563287, kd: 1.277035539479799}
      swing_knee: {kp: 2.674084694659689, kd: 0.06090765346125411}
      stance_ankle: {kp: 34.39194575511687, kd: 0.435960690685142}
      swing_ankle: {kp: 6.66963900824955, kd: 0.44958404474445013}
      hip_adduction: {kp: 15.582405255285527, kd: 1.0869121895250888}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12473541820691107, phi_a_st: 0.08090574566277722, dphi_b: -0.13182305992365195, dphi_k_st: 0.07510227838451368, dphi_k_sw: 0.11824947726973134, dphi_a_st: -0.07104195652495707, bias: -0.21966762259868797}
      inter_leg: {phi_t_st: 0.1481688855198326, phi_il: 0.07327150641526865, phi_k_st: 0.022668409609852294, phi_k_sw: -0.0647016879229337, phi_a_st: 0.02923219755556745, dphi_il: -0.27301471222622953, bias: 0.712182727120502}
      stance_knee: {phi_k_st: -0.11357583183837383, dphi_k_st: 0.02233855595895241, bias: 0.1083083927867424}
      swing_knee: {phi_k_sw: 0.0982580454336347, dphi_k_sw: -0.057143679663515946, bias: -0.11495496376936797}
      stance_ankle: {phi_b: -0.025241187191720173, phi_k_st: -0.061627013657138616, phi_a_st: 0.15139494175677495, phi_a_sw: 0.10605898046636902, dphi_t_st: 0.02195342252834144, dphi_il: 0.07273936228217476, dphi_k_st: -0.18742606015505306, dphi_a_st: -0.0022812561887930695, dphi_a_sw: 0.04807904230006719, bias: -0.39919519026599043}
      swing_ankle: {phi_a_sw: -0.05277977139337399, dphi_a_sw: 0.050715575060426135, bias: -0.03675863664981228}
      hip_adduction: {phi_a_st: 0.06767425102346561, dphi_a_st: 0.09688186119017486, phi_roll: -0.00956071139426818, phi_yaw: -0.09404773245328235, phi_add: 0.10894726809319263, dphi_roll: 0.26622599998721297, dphi_yaw: 0.07398800532255667, dphi_add: 0.06836017764740654, bias: 0.15698853566535373}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612312845011192, inter_leg: 1.116106531454647, stance_knee: 1.0172389373474973, swing_knee: 1.05125998156449, stance_ankle: 0.9972088014204803, swing_ankle: 0.9780152617707764, hip_adduction: 0.9941227829750663}
    pd_gains:
      upper_body: {kp: 36.84116288227361, kd: 1.0746444319289006}
      inter_leg: {kp: 28.09201700849788, kd: 0.26002013013426284}
      stance_knee: {kp: 39.661679149017765, kd: 1.2719618249383038}
      swing_knee: {kp: 2.7003421838324897, kd: 0.07934950790147637}
      stance_ankle: {kp: 34.42203811297789, kd: 0.44890333741348576}
      swing_ankle: {kp: 6.683765678134389, kd: 0.43139123152659087}
      hip_adduction: {kp: 15.555946967241905, kd: 1.1190043510304275}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15908000640200898, phi_a_st: 0.08109756382433825, dphi_b: -0.14464447070401945, dphi_k_st: 0.061493124329097495, dphi_k_sw: 0.08045248208958879, dphi_a_st: -0.07642599362145541, bias: -0.2465781174727179}
      inter_leg: {phi_t_st: 0.13588589413154506, phi_il: 0.10041105883289825, phi_k_st: 0.008042047807474736, phi_k_sw: -0.06675316280469727, phi_a_st: 0.022663309925532386, dphi_il: -0.2582852706174351, bias: 0.7318430573284657}
      stance_knee: {phi_k_st: -0.1150391009354673, dphi_k_st: -0.004290092202901774, bias: 0.13087422664971904}
      swing_knee: {phi_k_sw: 0.10904931756299568, dphi_k_sw: -0.05335524509877552, bias: -0.11287967214714374}
      stance_ankle: {phi_b: -0.026913503891762672, phi_k_st: -0.06083763851926453, phi_a_st: 0.16799218925531628, phi_a_sw: 0.14397887729817666, dphi_t_st: 0.05653594779214284, dphi_il: 0.0625278525503525, dphi_k_st: -0.15003005735779568, dphi_a_st: -0.020454899036959018, dphi_a_sw: 0.03429171286082521, bias: -0.4247574744879033}
      swing_ankle: {phi_a_sw: -0.056140789165846264, dphi_a_sw: 0.024215771501621283, bias: -4.516224747221683e-05}
      hip_adduction: {phi_a_st: 0.07336816204947619, dphi_a_st: 0.04070154533585433, phi_roll: -0.04678965880013179, phi_yaw: -0.08959711136123329, phi_add: 0.09355438431932753, dphi_roll: 0.29091419500906246, dphi_yaw: 0.052471859870081086, dphi_add: 0.04175177805999844, bias: 0.18018029559327575}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928848305285183, inter_leg: 1.136633637904404, stance_knee: 1.0108212023345429, swing_knee: 1.018612956848045, stance_ankle: 1.0066432266667171, swing_ankle: 0.9703400676975337, hip_adduction: 1.0049517842467586}
    pd_gains:
      upper_body: {kp: 36.843202766821776, kd: 1.1005606657115592}
      inter_leg: {kp: 28.09230853319011, kd: 0.2629923927697926}
      stance_knee: {kp: 39.59272804603542, kd: 1.2608531205438198}
      swing_knee: {kp: 2.6733644430324577, kd: 0.07163164211826294}
      stance_ankle: {kp: 34.38971154839042, kd: 0.42452830101972444}
      swing_ankle: {kp: 6.673878573779348, kd: 0.441587043637655}
      hip_adduction: {kp: 15.57591008568942, kd: 1.0615616748128947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13354710376206033, phi_a_st: 0.08227563928728504, dphi_b: -0.14172660544974164, dphi_k_st: 0.06826274875952786, dphi_k_sw: 0.08682379665032032, dphi_a_st: -0.052351435996414945, bias: -0.2455787954128135}
      inter_leg: {phi_t_st: 0.14486833100223281, phi_il: 0.0829339433646486, phi_k_st: 0.03438022318289609, phi_k_sw: -0.08266785488255804, phi_a_st: 0.02059804959462076, dphi_il: -0.2842937814672638, bias: 0.7297534285837066}
      stance_knee: {phi_k_st: -0.13125100066808335, dphi_k_st: 0.07706289417398077, bias: 0.11589300459766329}
      swing_knee: {phi_k_sw: 0.0782903213591943, dphi_k_sw: -0.04518919122667857, bias: -0.13218565233669843}
      stance_ankle: {phi_b: -0.039840534973868524, phi_k_st: -0.03575956781494853, phi_a_st: 0.1572422498327972, phi_a_sw: 0.12456571279422173, dphi_t_st: 0.03535580886026352, dphi_il: 0.05829594041100388, dphi_k_st: -0.18055732314495296, dphi_a_st: -0.009322933172127661, dphi_a_sw: 0.04859972647119673, bias: -0.41890804046258484}
      swing_ankle: {phi_a_sw: -0.05122353850194882, dphi_a_sw: 0.0401340076079372, bias: -0.026096954957526508}
      hip_adduction: {phi_a_st: 0.062411985349412225, dphi_a_st: 0.03303915384704659, phi_roll: -0.02880616993789459, phi_yaw: -0.0898491593869279, phi_add: 0.10529731060608494, dphi_roll: 0.2737119278733224, dphi_yaw: 0.06771841587401171, dphi_add: 0.04611376616579725, bias: 0.17848846590647904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9534429074914701, inter_leg: 1.1020857305206286, stance_knee: 1.0082915969212718, swing_knee: 1.0684603615766601, stance_ankle: 0.9766652987042519, swing_ankle: 0.9699425120187536, hip_adduction: 0.9970237802490135}
    pd_gains:
      upper_body: {kp: 36.84287256703381, kd: 1.096292274100133}
      inter_leg: {kp: 28.08481122854839, kd: 0.26642214966179906}
      stance_knee: {kp: 39.65930441670571, kd: 1.2946578509243565}
      swing_knee: {kp: 2.6779903964670058, kd: 0.08043470147560249}
      stance_ankle: {kp: 34.437483735622884, kd: 0.4326999412348037}
      swing_ankle: {kp: 6.703275661930746, kd: 0.42684577025879006}
      hip_adduction: {kp: 15.576025795103286, kd: 1.1028350662743704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15370850765684346, phi_a_st: 0.08660242556819014, dphi_b: -0.15980576260436452, dphi_k_st: 0.07478899003434514, dphi_k_sw: 0.10932324461573145, dphi_a_st: -0.07877818339052459, bias: -0.2395927217216271}
      inter_leg: {phi_t_st: 0.13817049047722157, phi_il: 0.06276259887841297, phi_k_st: 0.01709234066202283, phi_k_sw: -0.07283938029245793, phi_a_st: 0.028643932774074878, dphi_il: -0.2683655872137423, bias: 0.7235811197980931}
      stance_knee: {phi_k_st: -0.1342640168080233, dphi_k_st: 0.041852586524968975, bias: 0.09269461246593384}
      swing_knee: {phi_k_sw: 0.0822318227057352, dphi_k_sw: -0.05179637741100515, bias: -0.08706566001874028}
      stance_ankle: {phi_b: -0.030125030980189465, phi_k_st: -0.06556518369618615, phi_a_st: 0.13910301753931356, phi_a_sw: 0.15483921867473305, dphi_t_st: 0.03453463058863966, dphi_il: 0.06889108468153782, dphi_k_st: -0.16303255456873497, dphi_a_st: -0.0182743697182802, dphi_a_sw: 0.03142702684701906, bias: -0.41342784727905185}
      swing_ankle: {phi_a_sw: -0.04415023409601138, dphi_a_sw: 0.02994473232933348, bias: 0.004971845795767422}
      hip_adduction: {phi_a_st: 0.06876549316231674, dphi_a_st: 0.041165769383030605, phi_roll: -0.02508687931984626, phi_yaw: -0.08388000018255222, phi_add: 0.08400726718682566, dphi_roll: 0.2645228981109177, dphi_yaw: 0.04515275470024694, dphi_add: 0.03489551461431742, bias: 0.1842235424038901}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933037492366239, inter_leg: 1.1336021412282151, stance_knee: 1.011936224403842, swing_knee: 1.0270056235096272, stance_ankle: 1.0187847669145573, swing_ankle: 0.9933678881985585, hip_adduction: 0.9818475973683949}
    pd_gains:
      upper_body: {kp: 36.860340380103416, kd: 1.1110748763188558}
      inter_leg: {kp: 28.089013219195554, kd: 0.2429377882072778}
      stance_knee: {kp: 39.60726946005684, kd: 1.2913030160916787}
      swing_knee: {kp: 2.675964511849287, kd: 0.09443743124109633}
      stance_ankle: {kp: 34.379039279685166, kd: 0.45574631842663715}
      swing_ankle: {kp: 6.694818714001541, kd: 0.44742050892188967}
      hip_adduction: {kp: 15.620314515758427, kd: 1.0757087037037296}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11997979619991996, phi_a_st: 0.0719426782652183, dphi_b: -0.11201616727273507, dphi_k_st: 0.07063198271454124, dphi_k_sw: 0.0972665821023404, dphi_a_st: -0.0846020169062725, bias: -0.20733323450891947}
      inter_leg: {phi_t_st: 0.1521647219370129, phi_il: 0.05998180265694158, phi_k_st: 0.04121342769182732, phi_k_sw: -0.04726873757987096, phi_a_st: 0.0011176326944509155, dphi_il: -0.254722053038357, bias: 0.7143680078625007}
      stance_knee: {phi_k_st: -0.13144301712675824, dphi_k_st: 0.03113413467267397, bias: 0.1376973642149341}
      swing_knee: {phi_k_sw: 0.10332612386973755, dphi_k_sw: -0.015415739444947337, bias: -0.0747954638317522}
      stance_ankle: {phi_b: -0.027531534425909814, phi_k_st: -0.07380662482869149, phi_a_st: 0.17759529934735463, phi_a_sw: 0.1465800874871076, dphi_t_st: 0.019523446938128616, dphi_il: 0.09733043661643156, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.003915056534393368, dphi_a_sw: 0.03424447223567932, bias: -0.39864864447950515}
      swing_ankle: {phi_a_sw: -0.048639068796656824, dphi_a_sw: 0.033332427787467145, bias: -0.03420140314443777}
      hip_adduction: {phi_a_st: 0.07136037930496109, dphi_a_st: 0.04950299874472304, phi_roll: -0.0410520469055189, phi_yaw: -0.09864118875267829, phi_add: 0.06833164934900723, dphi_roll: 0.28118284001341737, dphi_yaw: 0.06687492106112479, dphi_add: 0.06147709543426458, bias: 0.14783279115838227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335916776262249, inter_leg: 1.1308405742075054, stance_knee: 0.9842276233726172, swing_knee: 1.0536129106356853, stance_ankle: 1.0169697740016403, swing_ankle: 0.9845085131259859, hip_adduction: 0.9962223726244368}
    pd_gains:
      upper_body: {kp: 36.85656155172976, kd: 1.0770521151390844}
      inter_leg: {kp: 28.024036538229623, kd: 0.24930703779702537}
      stance_knee: {kp: 39.63918385881876, kd: 1.258429306014548}
      swing_knee: {kp: 2.6758981242252213, kd: 0.08329368598840603}
      stance_ankle: {kp: 34.43125164139373, kd: 0.4546779985597343}
      swing_ankle: {kp: 6.656051419051972, kd: 0.4606712656483292}
      hip_adduction: {kp: 15.615041046223057, kd: 1.1002821398561224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13692064412444982, phi_a_st: 0.06514653111463271, dphi_b: -0.11290360304643703, dphi_k_st: 0.05245984837697675, dphi_k_sw: 0.10470541053142626, dphi_a_st: -0.0945700614721859, bias: -0.23588534453862875}
      inter_leg: {phi_t_st: 0.1548807191207302, phi_il: 0.06587009612269466, phi_k_st: 0.020164901786445727, phi_k_sw: -0.028917057929116027, phi_a_st: 0.022865922056333154, dphi_il: -0.2514231965213136, bias: 0.7126959089917544}
      stance_knee: {phi_k_st: -0.138059409666478, dphi_k_st: 0.016560766909567676, bias: 0.13875876165075832}
      swing_knee: {phi_k_sw: 0.09026907303948972, dphi_k_sw: -0.020630844891476076, bias: -0.07696650302237902}
      stance_ankle: {phi_b: -0.011568488590338183, phi_k_st: -0.06420079807860703, phi_a_st: 0.16301594099738076, phi_a_sw: 0.153086217646741, dphi_t_st: 0.022505727921492174, dphi_il: 0.07090274368889157, dphi_k_st: -0.1580663242685813, dphi_a_st: 0.011400387472694253, dphi_a_sw: 0.04093282311888508, bias: -0.3990350139569876}
      swing_ankle: {phi_a_sw: -0.04841520952425186, dphi_a_sw: 0.022415696912320524, bias: -0.023993616493398925}
      hip_adduction: {phi_a_st: 0.08108484105172079, dphi_a_st: 0.054194215644759104, phi_roll: -0.010786658110382805, phi_yaw: -0.07218559055650087, phi_add: 0.06731143283285197, dphi_roll: 0.2805537589161355, dphi_yaw: 0.04933099994361324, dphi_add: 0.061641755431183234, bias: 0.14412210448522558}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9619589269147973, inter_leg: 1.1223233437166722, stance_knee: 0.9843223852860874, swing_knee: 1.04782405389603, stance_ankle: 0.9947509430316298, swing_ankle: 0.9741296237442898, hip_adduction: 1.0121762235755072}
    pd_gains:
      upper_body: {kp: 36.829624418622345, kd: 1.0717806353509962}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.62508609367178, kd: 1.295040256946789}
      swing_knee: {kp: 2.684537995488701, kd: 0.08274812043484232}
      stance_ankle: {kp: 34.39296258741222, kd: 0.453963120228915}
      swing_ankle: {kp: 6.680426564479195, kd: 0.4331282018966745}
      hip_adduction: {kp: 15.555030851061957, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1540601338888071, phi_a_st: 0.08889479298125477, dphi_b: -0.1423723536956066, dphi_k_st: 0.0665550026650997, dphi_k_sw: 0.10466038086998918, dphi_a_st: -0.07556700858527697, bias: -0.2372048428678657}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.06289051015375217, phi_k_st: 0.00949984092797805, phi_k_sw: -0.06615457687037452, phi_a_st: 0.003155823951546113, dphi_il: -0.2489214268124876, bias: 0.7292014591067117}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: -0.0007587907555541779, bias: 0.11692193005970851}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.07583307457508964, bias: -0.11017137046188362}
      stance_ankle: {phi_b: -0.027611443383551818, phi_k_st: -0.059345220493866375, phi_a_st: 0.1954105469570285, phi_a_sw: 0.12813830337884294, dphi_t_st: 0.054407926840774876, dphi_il: 0.056455443612224036, dphi_k_st: -0.1566661959228551, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.05048796662657802, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.0375610175048107, bias: -0.02185153965337306}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.12223256812915029, phi_roll: -0.0007121917062652932, phi_yaw: -0.09121516412689065, phi_add: 0.11535062638163951, dphi_roll: 0.30748449484975504, dphi_yaw: 0.06972399661707372, dphi_add: 0.06684901516432568, bias: 0.1768619695672815}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9403666311871606, inter_leg: 1.0991328582112072, stance_knee: 1.0085699199540836, swing_knee: 1.0605708214728753, stance_ankle: 0.9772870265135243, swing_ankle: 0.9737469207757931, hip_adduction: 0.9959037978753906}
    pd_gains:
      upper_body: {kp: 36.83086667607636, kd: 1.1011570511364654}
      inter_leg: {kp: 28.018824211759707, kd: 0.26790730566139614}
      stance_knee: {kp: 39.63311833721081, kd: 1.2666062089562276}
      swing_knee: {kp: 2.6810446313431444, kd: 0.07489152075481488}
      stance_ankle: {kp: 34.39394023863647, kd: 0.42861515516741555}
      swing_ankle: {kp: 6.707926064167072, kd: 0.4365362028465111}
      hip_adduction: {kp: 15.58486143775904, kd: 1.101758087979878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13632353426279262, phi_a_st: 0.0853115211635706, dphi_b: -0.12367664833698039, dphi_k_st: 0.0867950726833958, dphi_k_sw: 0.10941187520358149, dphi_a_st: -0.0948105754701997, bias: -0.23950535530559347}
      inter_leg: {phi_t_st: 0.1524015960887064, phi_il: 0.05941305849938677, phi_k_st: 0.033219397935058445, phi_k_sw: -0.06451491543097762, phi_a_st: 0.019439752302027467, dphi_il: -0.24318014959924034, bias: 0.7225290426047661}
      stance_knee: {phi_k_st: -0.1237874388750566, dphi_k_st: 0.024083025103612786, bias: 0.1387243110252175}
      swing_knee: {phi_k_sw: 0.0881337761859381, dphi_k_sw: -0.07850219772415032, bias: -0.08275518182760246}
      stance_ankle: {phi_b: -0.012484715306413027, phi_k_st: -0.05658948379689004, phi_a_st: 0.1943939164501457, phi_a_sw: 0.1406531679510136, dphi_t_st: 0.022367167257993207, dphi_il: 0.054183649472634085, dphi_k_st: -0.16275695782747532, dphi_a_st: -0.005684367826378328, dphi_a_sw: 0.05806718825748603, bias: -0.40101612334035264}
      swing_ankle: {phi_a_sw: -0.04522395542625003, dphi_a_sw: 0.04378569103367568, bias: -0.02558630037964843}
      hip_adduction: {phi_a_st: 0.0715221724011968, dphi_a_st: 0.06465669109721531, phi_roll: -0.012601203085784203, phi_yaw: -0.08232087622233489, phi_add: 0.05343044432195024, dphi_roll: 0.2868201923174768, dphi_yaw: 0.0737118311202091, dphi_add: 0.07390532433914364, bias: 0.15600395637018016}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9371327769367902, inter_leg: 1.1402933824224333, stance_knee: 1.0102335514090437, swing_knee: 1.0501218197925863, stance_ankle: 0.9683373298058902, swing_ankle: 0.955757476188979, hip_adduction: 0.9958142455573235}
    pd_gains:
      upper_body: {kp: 36.83765513114537, kd: 1.100733933563481}
      inter_leg: {kp: 28.020800911612533, kd: 0.2581389316631745}
      stance_knee: {kp: 39.64307819237884, kd: 1.2607303664674372}
      swing_knee: {kp: 2.679604727110224, kd: 0.06660830503269968}
      stance_ankle: {kp: 34.42902748298635, kd: 0.4457229887159815}
      swing_ankle: {kp: 6.6608862475241795, kd: 0.4434973965686995}
      hip_adduction: {kp: 15.57421990814492, kd: 1.0978090143208528}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13633702511389692, phi_a_st: 0.06005877364400943, dphi_b: -0.11317235449758777, dphi_k_st: 0.05543332982295414, dphi_k_sw: 0.10205412810464011, dphi_a_st: -0.10258351798256354, bias: -0.21755558848472867}
      inter_leg: {phi_t_st: 0.15071255378345064, phi_il: 0.06252611126667254, phi_k_st: 0.030682965149069624, phi_k_sw: -0.05034135572396549, phi_a_st: 0.030295296416940263, dphi_il: -0.2544478661174279, bias: 0.7036489001043034}
      stance_knee: {phi_k_st: -0.10605243175865325, dphi_k_st: 0.006386384155367004, bias: 0.13032346020636396}
      swing_knee: {phi_k_sw: 0.09581925171865299, dphi_k_sw: -0.016272099875198048, bias: -0.12965689146515413}
      stance_ankle: {phi_b: -0.014146757821066233, phi_k_st: -0.057682885618048234, phi_a_st: 0.16570954818077627, phi_a_sw: 0.14171780265571748, dphi_t_st: 0.03169175165722861, dphi_il: 0.08555633706376159, dphi_k_st: -0.15674337028451302, dphi_a_st: 0.01341785579452631, dphi_a_sw: 0.04164083633099029, bias: -0.3974585097932111}
      swing_ankle: {phi_a_sw: -0.049644149869400744, dphi_a_sw: 0.05101528254347002, bias: -0.03187187913319004}
      hip_adduction: {phi_a_st: 0.0749061388450261, dphi_a_st: 0.054326598296435644, phi_roll: -0.018595590157525047, phi_yaw: -0.06851640445811549, phi_add: 0.0647940960933481, dphi_roll: 0.28544839322179294, dphi_yaw: 0.06872477822395344, dphi_add: 0.060378114595870544, bias: 0.17208672707831546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9741436069177356, inter_leg: 1.1414270762802254, stance_knee: 0.9807302943331875, swing_knee: 1.0422938146597664, stance_ankle: 0.966441902573041, swing_ankle: 0.9821658679200086, hip_adduction: 1.007720331326983}
    pd_gains:
      upper_body: {kp: 36.83476751382062, kd: 1.085189890029842}
      inter_leg: {kp: 28.039521174676764, kd: 0.26049538457999094}
      stance_knee: {kp: 39.612250841761366, kd: 1.2755842894076965}
      swing_knee: {kp: 2.678250769947068, kd: 0.08725112393571637}
      stance_ankle: {kp: 34.43094625603047, kd: 0.4421524864518753}
      swing_ankle: {kp: 6.70006608644695, kd: 0.4762527822051908}
      hip_adduction: {kp: 15.622170549083414, kd: 1.080924946269825}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1661365868026587, phi_a_st: 0.07738608831133237, dphi_b: -0.16494993858162582, dphi_k_st: 0.0772685222362873, dphi_k_sw: 0.0971142401503714, dphi_a_st: -0.07125162939035856, bias: -0.23387238747313552}
      inter_leg: {phi_t_st: 0.17305771052801378, phi_il: 0.05994341652228692, phi_k_st: 0.03350017374218531, phi_k_sw: -0.06114384538986579, phi_a_st: 0.028490208886601052, dphi_il: -0.24601335587691567, bias: 0.7039677330198344}
      stance_knee: {phi_k_st: -0.13167605548695205, dphi_k_st: 0.02209147755436113, bias: 0.1253422789849241}
      swing_knee: {phi_k_sw: 0.10357937125829855, dphi_k_sw: -0.02264994578490775, bias: -0.0850636324643781}
      stance_ankle: {phi_b: -0.0009190395645293761, phi_k_st: -0.07484497569728661, phi_a_st: 0.15106958699778025, phi_a_sw: 0.12658366047923253, dphi_t_st: 0.05585913553951893, dphi_il: 0.06961105219450871, dphi_k_st: -0.1635945183227295, dphi_a_st: -0.012794215492269317, dphi_a_sw: 0.045395213370927834, bias: -0.40501734760929237}
      swing_ankle: {phi_a_sw: -0.05471785413583517, dphi_a_sw: 0.04602471815270069, bias: -0.039120613463758135}
      hip_adduction: {phi_a_st: 0.08381618658357924, dphi_a_st: 0.0632288399083395, phi_roll: -0.000997773383052911, phi_yaw: -0.08007536746712612, phi_add: 0.06969663593796072, dphi_roll: 0.28988911607776807, dphi_yaw: 0.07898573393037396, dphi_add: 0.024096645810641994, bias: 0.172952993277291}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369273310763093, inter_leg: 1.1328834066232518, stance_knee: 0.9808326529725646, swing_knee: 1.0442523651509494, stance_ankle: 0.9880737449422375, swing_ankle: 0.983784271427192, hip_adduction: 0.9917360888389272}
    pd_gains:
      upper_body: {kp: 36.85482023695042, kd: 1.0926490673216105}
      inter_leg: {kp: 28.079765106539604, kd: 0.2429966512588765}
      stance_knee: {kp: 39.64110706162401, kd: 1.297326792668185}
      swing_knee: {kp: 2.6796173699789443, kd: 0.0634626767967108}
      stance_ankle: {kp: 34.41280113387112, kd: 0.43644141574527706}
      swing_ankle: {kp: 6.696998292983907, kd: 0.4519383164269662}
      hip_adduction: {kp: 15.588262103619705, kd: 1.0876619066873017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11973109794113282, phi_a_st: 0.08136844425252948, dphi_b: -0.13864477378993348, dphi_k_st: 0.07280038225283315, dphi_k_sw: 0.09463180761228664, dphi_a_st: -0.06896177080068089, bias: -0.20613358377585886}
      inter_leg: {phi_t_st: 0.14124480794894875, phi_il: 0.062218535124368084, phi_k_st: 0.022336953966370553, phi_k_sw: -0.07305071092484873, phi_a_st: -0.006106177276286885, dphi_il: -0.2692799471809312, bias: 0.7121793805384435}
      stance_knee: {phi_k_st: -0.12362658965604817, dphi_k_st: 0.017118079397321576, bias: 0.1176093550826236}
      swing_knee: {phi_k_sw: 0.09785336306157374, dphi_k_sw: -0.07334293423692712, bias: -0.11911451831668944}
      stance_ankle: {phi_b: -0.022003252391763133, phi_k_st: -0.047981281217827264, phi_a_st: 0.1557149122501839, phi_a_sw: 0.11787062276076334, dphi_t_st: 0.024715504505099833, dphi_il: 0.07080824138037894, dphi_k_st: -0.18263238533636814, dphi_a_st: -0.0025533286359757956, dphi_a_sw: 0.045876651075176425, bias: -0.40733076528117357}
      swing_ankle: {phi_a_sw: -0.0861152359188145, dphi_a_sw: 0.06502747212389283, bias: -0.021717489336577682}
      hip_adduction: {phi_a_st: 0.07295993318495674, dphi_a_st: 0.045231225095842015, phi_roll: -0.024786691860388534, phi_yaw: -0.07901302294359533, phi_add: 0.11051821753158307, dphi_roll: 0.3122970161951962, dphi_yaw: 0.05316517588252257, dphi_add: 0.021691302326688377, bias: 0.17015263729236935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9725007410973512, inter_leg: 1.1307392054927332, stance_knee: 1.0110768532351864, swing_knee: 1.056017673631746, stance_ankle: 0.9679195307339675, swing_ankle: 0.9857965495718157, hip_adduction: 1.0738491179744458}
    pd_gains:
      upper_body: {kp: 36.845714712619355, kd: 1.0938044785123577}
      inter_leg: {kp: 28.0810140189648, kd: 0.27525172827912847}
      stance_knee: {kp: 39.657739624134905, kd: 1.2634691522596577}
      swing_knee: {kp: 2.7046311213945424, kd: 0.07534989285583593}
      stance_ankle: {kp: 34.43896552752399, kd: 0.45861485679357605}
      swing_ankle: {kp: 6.712858616724402, kd: 0.4285063374420662}
      hip_adduction: {kp: 15.557694662715265, kd: 1.1116311929066502}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13714958726166682, phi_a_st: 0.0878049413701112, dphi_b: -0.15535990231246816, dphi_k_st: 0.09121860681259185, dphi_k_sw: 0.0822566270386797, dphi_a_st: -0.057039724440378414, bias: -0.20214707854072447}
      inter_leg: {phi_t_st: 0.1507791944522732, phi_il: 0.04006465746604668, phi_k_st: 0.02727632897922908, phi_k_sw: -0.05161145652532616, phi_a_st: 0.024009702081374193, dphi_il: -0.25994616873956555, bias: 0.738668017155188}
      stance_knee: {phi_k_st: -0.13584112900558937, dphi_k_st: 0.04970368263447754, bias: 0.11026539966237274}
      swing_knee: {phi_k_sw: 0.09363777329068149, dphi_k_sw: -0.02312020660970357, bias: -0.10343390126930867}
      stance_ankle: {phi_b: -0.05839576233898672, phi_k_st: -0.05087025560245148, phi_a_st: 0.19520267289506682, phi_a_sw: 0.13862474496089786, dphi_t_st: 0.056815436296136675, dphi_il: 0.06584385529802628, dphi_k_st: -0.14395751412208835, dphi_a_st: 0.02991592051752088, dphi_a_sw: 0.03441963840891462, bias: -0.41454890198954764}
      swing_ankle: {phi_a_sw: -0.07881385408830177, dphi_a_sw: 0.0704096962596156, bias: -0.0038596595828349987}
      hip_adduction: {phi_a_st: 0.06113517117296273, dphi_a_st: 0.037152949128332266, phi_roll: -0.0316036014333079, phi_yaw: -0.0956398015311642, phi_add: 0.09898580357155531, dphi_roll: 0.3199284920329692, dphi_yaw: 0.05349531463102601, dphi_add: 0.040246446471976116, bias: 0.18953162689725356}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9389287057413856, inter_leg: 1.1355444111726147, stance_knee: 1.0034386899378813, swing_knee: 1.0559814064922313, stance_ankle: 1.0176469972355624, swing_ankle: 0.9768390015874884, hip_adduction: 0.9830518786455575}
    pd_gains:
      upper_body: {kp: 36.8368496813821, kd: 1.1098765691679378}
      inter_leg: {kp: 28.020161849996114, kd: 0.2519623312487574}
      stance_knee: {kp: 39.60684881631275, kd: 1.284369279147606}
      swing_knee: {kp: 2.673176681094333, kd: 0.0908729709099869}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.690286330892142, kd: 0.45322327863171147}
      hip_adduction: {kp: 15.613636908917215, kd: 1.0937733150127016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.060375225811650814, dphi_b: -0.11585754170661933, dphi_k_st: 0.06536347329791974, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.0866817961048585, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.053043672713408645, phi_k_st: 0.03888531284618384, phi_k_sw: -0.0773882332724935, phi_a_st: 0.02447047467562471, dphi_il: -0.2550348173754655, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.030519446349200723, bias: 0.13451276078220034}
      swing_knee: {phi_k_sw: 0.09954014933574591, dphi_k_sw: -0.012101114611350999, bias: -0.07617147535732699}
      stance_ankle: {phi_b: -0.023094889399499892, phi_k_st: -0.0764129814020275, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.025055809538317937, dphi_il: 0.0643709635883626, dphi_k_st: -0.18791722398796742, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.041664886067943795, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.030889867057982794, bias: -0.03627169304533335}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.06504661747842035, phi_roll: -0.015875991441306612, phi_yaw: -0.06821076977408778, phi_add: 0.062321915497560935, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.06413812175962938, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9176799693678017, inter_leg: 1.1301492776410382, stance_knee: 1.0303933665382594, swing_knee: 1.0496192100612844, stance_ankle: 1.0160854202277676, swing_ankle: 0.9963881227582853, hip_adduction: 1.0414525500591505}
    pd_gains:
      upper_body: {kp: 36.84695862975, kd: 1.0987303821255314}
      inter_leg: {kp: 28.06093596148392, kd: 0.2652162163762701}
      stance_knee: {kp: 39.597789636894774, kd: 1.268108689988615}
      swing_knee: {kp: 2.688718511023718, kd: 0.08043985297554512}
      stance_ankle: {kp: 34.43940453159281, kd: 0.4522916689258396}
      swing_ankle: {kp: 6.693174971716218, kd: 0.4402277436446623}
      hip_adduction: {kp: 15.59128019757707, kd: 1.1158870224693935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13007410345995998, phi_a_st: 0.06915260375262357, dphi_b: -0.13700684910263505, dphi_k_st: 0.04855210131595669, dphi_k_sw: 0.1008455547017906, dphi_a_st: -0.06863360345353903, bias: -0.2187341412205123}
      inter_leg: {phi_t_st: 0.1255601271537235, phi_il: 0.06054573707599492, phi_k_st: 0.01309728263674675, phi_k_sw: -0.058381879600240834, phi_a_st: 0.0038265525897547975, dphi_il: -0.23778735819487584, bias: 0.7189140454204551}
      stance_knee: {phi_k_st: -0.13365341562638466, dphi_k_st: 0.0675927934198289, bias: 0.12194207070029679}
      swing_knee: {phi_k_sw: 0.08976322467073455, dphi_k_sw: -0.07975067529604266, bias: -0.12771824112235247}
      stance_ankle: {phi_b: -0.007835036419882742, phi_k_st: -0.048363750883005145, phi_a_st: 0.1775461565806582, phi_a_sw: 0.14296534834047908, dphi_t_st: 0.03177265492567006, dphi_il: 0.08145107447165312, dphi_k_st: -0.1566814118013087, dphi_a_st: -0.0018999853305685975, dphi_a_sw: 0.06592462577902769, bias: -0.40823449500838327}
      swing_ankle: {phi_a_sw: -0.04685691302650236, dphi_a_sw: 0.0317367882414094, bias: -0.017893706871754227}
      hip_adduction: {phi_a_st: 0.08281149398481084, dphi_a_st: 0.06436760885940165, phi_roll: -0.030434038204547646, phi_yaw: -0.09290209475483341, phi_add: 0.045686123826341955, dphi_roll: 0.29746993795659643, dphi_yaw: 0.05809604558020324, dphi_add: 0.06472872724620678, bias: 0.17567114289499003}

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
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1378915531920963, stance_knee: 1.0110874949762167, swing_knee: 1.0518388502185618, stance_ankle: 1.0141374002945216, swing_ankle: 0.9857286013688548, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.103160975915329}
      inter_leg: {kp: 28.022581509863155, kd: 0.2525146301293766}
      stance_knee: {kp: 39.614964324633114, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.08157582586153207}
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
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.05603178487616607, dphi_b: -0.15172383136201611, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.09702548184006551, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07443126655740619, phi_a_st: 0.030857673440857162, dphi_il: -0.2484064150296961, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.027222436970987637, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08934383351802494, dphi_k_sw: -0.021210433771672872, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.017917121445739915, phi_k_st: -0.06454791947739952, phi_a_st: 0.16691182256594303, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03297734786313355, dphi_il: 0.07398081024013498, dphi_k_st: -0.1567704749121028, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.023432669824138167, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.014670737550546903, phi_yaw: -0.07180293662422144, phi_add: 0.07194357399535335, dphi_roll: 0.28583093241216684, dphi_yaw: 0.06311101089607307, dphi_add: 0.0707880378029742, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9170217992595362, inter_leg: 1.1281251593910369, stance_knee: 0.9772582647962904, swing_knee: 1.0488441092630427, stance_ankle: 1.0024392792793997, swing_ankle: 0.9850750463167051, hip_adduction: 0.9866153767986277}
    pd_gains:
      upper_body: {kp: 36.86043181923726, kd: 1.0774240898769234}
      inter_leg: {kp: 28.08707035269666, kd: 0.25077318453276914}
      stance_knee: {kp: 39.59511640267318, kd: 1.2687348085721504}
      swing_knee: {kp: 2.679727563859392, kd: 0.06084972143419853}
      stance_ankle: {kp: 34.43685097078351, kd: 0.4725373474176518}
      swing_ankle: {kp: 6.709642788539772, kd: 0.44785367802821435}
      hip_adduction: {kp: 15.582347795299583, kd: 1.0788486008462637}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1292670312475834, phi_a_st: 0.10016628817236527, dphi_b: -0.13505995360148604, dphi_k_st: 0.08663440271005186, dphi_k_sw: 0.09949993144726675, dphi_a_st: -0.09596773033215371, bias: -0.23164354849294133}
      inter_leg: {phi_t_st: 0.14071573198814127, phi_il: 0.047467634480144086, phi_k_st: 0.026715508246654307, phi_k_sw: -0.06844163637827967, phi_a_st: 0.001185561686637011, dphi_il: -0.2832941571669299, bias: 0.7184576046999814}
      stance_knee: {phi_k_st: -0.13287244108321047, dphi_k_st: 0.00436287759810268, bias: 0.12584241886151548}
      swing_knee: {phi_k_sw: 0.09810045276001358, dphi_k_sw: -0.08556897577422364, bias: -0.1298039691545813}
      stance_ankle: {phi_b: -0.04268011873929054, phi_k_st: -0.045145337657374954, phi_a_st: 0.13476120437759057, phi_a_sw: 0.1355267993877122, dphi_t_st: 0.022445250388431, dphi_il: 0.08595924433479536, dphi_k_st: -0.18306726908781662, dphi_a_st: -0.018863367398229483, dphi_a_sw: 0.043276772199564995, bias: -0.4044788958861122}
      swing_ankle: {phi_a_sw: -0.04873561984179049, dphi_a_sw: 0.04628907156737177, bias: -0.009561742356431781}
      hip_adduction: {phi_a_st: 0.07021884118087698, dphi_a_st: 0.08522668366646785, phi_roll: -0.01680844599339906, phi_yaw: -0.07406646958077542, phi_add: 0.04923919048054373, dphi_roll: 0.2818863167958595, dphi_yaw: 0.04547494805189332, dphi_add: 0.05669087728956117, bias: 0.17208283534092414}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9077228056175494, inter_leg: 1.1432911906944736, stance_knee: 0.983889654721978, swing_knee: 1.0546047998984687, stance_ankle: 1.0181398145758327, swing_ankle: 0.9652739178045118, hip_adduction: 1.0074673647571475}
    pd_gains:
      upper_body: {kp: 36.84959210069596, kd: 1.0773787768123009}
      inter_leg: {kp: 28.0157044492598, kd: 0.25725979277902983}
      stance_knee: {kp: 39.61749852100232, kd: 1.2828537380956457}
      swing_knee: {kp: 2.6836864890263583, kd: 0.07578077741182311}
      stance_ankle: {kp: 34.474875960821954, kd: 0.4482720122341741}
      swing_ankle: {kp: 6.6540149099466195, kd: 0.43983618279072634}
      hip_adduction: {kp: 15.617638386445417, kd: 1.1037451009486212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14119787606446887, phi_a_st: 0.07206973967918695, dphi_b: -0.12013761979224401, dphi_k_st: 0.056748465767517256, dphi_k_sw: 0.11042647081367524, dphi_a_st: -0.09493030700029387, bias: -0.21651209681456374}
      inter_leg: {phi_t_st: 0.1537513540504829, phi_il: 0.06564080987480136, phi_k_st: 0.030092893195008012, phi_k_sw: -0.029265230692860283, phi_a_st: 0.015515608126045802, dphi_il: -0.2540329199016472, bias: 0.7120014133198321}
      stance_knee: {phi_k_st: -0.13756399984882112, dphi_k_st: 0.026830200440068078, bias: 0.13884931305379855}
      swing_knee: {phi_k_sw: 0.08572231607347502, dphi_k_sw: -0.015637190016774195, bias: -0.07501364887551883}
      stance_ankle: {phi_b: -0.010740917170368337, phi_k_st: -0.05742631327066067, phi_a_st: 0.16533387714557685, phi_a_sw: 0.13974802845760464, dphi_t_st: 0.042924921502033676, dphi_il: 0.07393688627905952, dphi_k_st: -0.1524828069439823, dphi_a_st: 0.027530560873670333, dphi_a_sw: 0.03454174763927283, bias: -0.40427361227942515}
      swing_ankle: {phi_a_sw: -0.04693431095695666, dphi_a_sw: 0.02639423722003611, bias: -0.015068933231493734}
      hip_adduction: {phi_a_st: 0.06869192152628428, dphi_a_st: 0.05750382052359041, phi_roll: -0.0118366816523342, phi_yaw: -0.07795331363134322, phi_add: 0.0705567093656251, dphi_roll: 0.2984034518741661, dphi_yaw: 0.06422688234689776, dphi_add: 0.07442532821582871, bias: 0.14631322185504156}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9257054707517585, inter_leg: 1.1226723959825113, stance_knee: 1.0019801842441667, swing_knee: 1.037022394686991, stance_ankle: 0.9850859783855211, swing_ankle: 0.978808874721143, hip_adduction: 1.0000007617384152}
    pd_gains:
      upper_body: {kp: 36.834947786134336, kd: 1.0761034410187105}
      inter_leg: {kp: 28.072470088136605, kd: 0.25905024055757264}
      stance_knee: {kp: 39.634072242458444, kd: 1.280618853334201}
      swing_knee: {kp: 2.67557708438656, kd: 0.08027519735121766}
      stance_ankle: {kp: 34.40254850761909, kd: 0.4572336862311443}
      swing_ankle: {kp: 6.709975770963433, kd: 0.4159898610375229}
      hip_adduction: {kp: 15.550433566104617, kd: 1.1105674576643847}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15052206871999402, phi_a_st: 0.10036288258972342, dphi_b: -0.13526608674568205, dphi_k_st: 0.08833320936238136, dphi_k_sw: 0.10557242820745744, dphi_a_st: -0.09826009181411809, bias: -0.23910398083079065}
      inter_leg: {phi_t_st: 0.14335560549708148, phi_il: 0.046156859393419465, phi_k_st: 0.02864938385979303, phi_k_sw: -0.05123464981729852, phi_a_st: 0.005949967467800136, dphi_il: -0.27864901831416344, bias: 0.7059613805161489}
      stance_knee: {phi_k_st: -0.1293971145585909, dphi_k_st: 0.007527941170198985, bias: 0.14322085396621914}
      swing_knee: {phi_k_sw: 0.0865053183127809, dphi_k_sw: 0.000803903597111754, bias: -0.08571400812371611}
      stance_ankle: {phi_b: -0.03694100081455107, phi_k_st: -0.05306183718982293, phi_a_st: 0.14622437076340628, phi_a_sw: 0.1354239678414742, dphi_t_st: 0.033498256771825594, dphi_il: 0.053888186604333664, dphi_k_st: -0.18954135880402342, dphi_a_st: -0.002098060526944634, dphi_a_sw: 0.04248154791040725, bias: -0.40850454645662176}
      swing_ankle: {phi_a_sw: -0.06208326950058024, dphi_a_sw: 0.060527238521018656, bias: -0.024199539191737923}
      hip_adduction: {phi_a_st: 0.07523531366421697, dphi_a_st: 0.11413303948440652, phi_roll: -0.002981505072578597, phi_yaw: -0.09372218665529412, phi_add: 0.09711897649577036, dphi_roll: 0.31233543708863126, dphi_yaw: 0.06529521329067005, dphi_add: 0.039865317888131455, bias: 0.16578814594132646}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296412489752438, inter_leg: 1.1336264216649188, stance_knee: 0.9662138989760095, swing_knee: 1.0491835537440817, stance_ankle: 0.9915652647123422, swing_ankle: 0.9946750279347069, hip_adduction: 1.0809898232175468}
    pd_gains:
      upper_body: {kp: 36.85683622193666, kd: 1.100297097946592}
      inter_leg: {kp: 28.079835191350696, kd: 0.2510139463018359}
      stance_knee: {kp: 39.59769774087945, kd: 1.294645473610234}
      swing_knee: {kp: 2.685152046013374, kd: 0.0652149414715636}
      stance_ankle: {kp: 34.417300305324936, kd: 0.4704701207701073}
      swing_ankle: {kp: 6.698450774073587, kd: 0.440700389353803}
      hip_adduction: {kp: 15.568837690126522, kd: 1.0844637748538493}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1354008965775031, phi_a_st: 0.06980081922833442, dphi_b: -0.1261727663604148, dphi_k_st: 0.06763850029437918, dphi_k_sw: 0.09571681518340233, dphi_a_st: -0.06780864511573721, bias: -0.21986918398038097}
      inter_leg: {phi_t_st: 0.1489921110222344, phi_il: 0.06705635316163774, phi_k_st: 0.005869784795213125, phi_k_sw: -0.07252041883972153, phi_a_st: 0.010521671955793031, dphi_il: -0.24445651937190857, bias: 0.7226252092353075}
      stance_knee: {phi_k_st: -0.10718431757595312, dphi_k_st: 0.06220700890194101, bias: 0.10890280745332592}
      swing_knee: {phi_k_sw: 0.09270779473342429, dphi_k_sw: -0.06280344678753745, bias: -0.0884163001297394}
      stance_ankle: {phi_b: -0.017783304927616768, phi_k_st: -0.03563527742855756, phi_a_st: 0.14430985097356533, phi_a_sw: 0.11717341393048576, dphi_t_st: 0.04571601467914981, dphi_il: 0.0624372212899056, dphi_k_st: -0.14666536645961875, dphi_a_st: 0.0035550050814539256, dphi_a_sw: 0.0445492552362139, bias: -0.4085431498192963}
      swing_ankle: {phi_a_sw: -0.10018519233066361, dphi_a_sw: 0.07064788693433018, bias: -0.03646624627266405}
      hip_adduction: {phi_a_st: 0.0707295906544861, dphi_a_st: 0.042206013746585704, phi_roll: -0.007213856787375502, phi_yaw: -0.08633978065722088, phi_add: 0.0911184227018666, dphi_roll: 0.3080436712927283, dphi_yaw: 0.06956104805162046, dphi_add: 0.06473899356089993, bias: 0.17026617732349478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9093588757274713, inter_leg: 1.1478880000845693, stance_knee: 0.9846817292352029, swing_knee: 1.0468657414658702, stance_ankle: 0.9964810217539446, swing_ankle: 0.9634818648035461, hip_adduction: 1.0101271777048724}
    pd_gains:
      upper_body: {kp: 36.85077394918331, kd: 1.0775440596070402}
      inter_leg: {kp: 28.087747033261657, kd: 0.2611588735872786}
      stance_knee: {kp: 39.60796526570122, kd: 1.2814499015693936}
      swing_knee: {kp: 2.6899412293303975, kd: 0.08247671235073063}
      stance_ankle: {kp: 34.475765784609486, kd: 0.45008507535506354}
      swing_ankle: {kp: 6.677067515480173, kd: 0.435916277475159}
      hip_adduction: {kp: 15.609207461236954, kd: 1.1017439794089274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13482040352669933, phi_a_st: 0.08211136614575776, dphi_b: -0.1428731112868964, dphi_k_st: 0.061748974371058404, dphi_k_sw: 0.09897534133245216, dphi_a_st: -0.07842394290894446, bias: -0.23387128727667658}
      inter_leg: {phi_t_st: 0.14580890871783797, phi_il: 0.051067737573068116, phi_k_st: 0.0023919818964780017, phi_k_sw: -0.08960952497813177, phi_a_st: 0.024734828815396365, dphi_il: -0.2551679243473156, bias: 0.7324750632080791}
      stance_knee: {phi_k_st: -0.1396889176542586, dphi_k_st: 0.020848125267726253, bias: 0.11780178270056975}
      swing_knee: {phi_k_sw: 0.09053166178494401, dphi_k_sw: -0.05934075476346984, bias: -0.11102527412904674}
      stance_ankle: {phi_b: -0.012955793491139624, phi_k_st: -0.062232573070885706, phi_a_st: 0.15487653768640736, phi_a_sw: 0.12938573295831124, dphi_t_st: 0.05527735367827733, dphi_il: 0.06825815719735343, dphi_k_st: -0.16700486056953032, dphi_a_st: 0.015403265343483769, dphi_a_sw: 0.06795987796191626, bias: -0.4088823874541296}
      swing_ankle: {phi_a_sw: -0.05394843081128542, dphi_a_sw: 0.01805891774572958, bias: -0.013234164628412912}
      hip_adduction: {phi_a_st: 0.07401903109634073, dphi_a_st: 0.03740363768266271, phi_roll: -0.03640004273203388, phi_yaw: -0.080628902495984, phi_add: 0.07257662661375658, dphi_roll: 0.2964116004204364, dphi_yaw: 0.05187811201279359, dphi_add: 0.07533107804617376, bias: 0.13939784257720325}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395843094437824, inter_leg: 1.132259900367565, stance_knee: 0.9856143630840073, swing_knee: 1.03760277853677, stance_ankle: 1.0023679046157974, swing_ankle: 0.9905405001592755, hip_adduction: 1.0034457294816708}
    pd_gains:
      upper_body: {kp: 36.8567798715626, kd: 1.0838199243909656}
      inter_leg: {kp: 28.08215546202585, kd: 0.2580108929627823}
      stance_knee: {kp: 39.64062971842893, kd: 1.2680740117261498}
      swing_knee: {kp: 2.6789230511098694, kd: 0.06323850777776029}
      stance_ankle: {kp: 34.44042689422132, kd: 0.4680247807239589}
      swing_ankle: {kp: 6.677519725618005, kd: 0.44610350518944825}
      hip_adduction: {kp: 15.578399953707251, kd: 1.106560268062224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1264231136381714, phi_a_st: 0.08353285896097107, dphi_b: -0.1270577968338199, dphi_k_st: 0.0757062456397672, dphi_k_sw: 0.10254640270402929, dphi_a_st: -0.0914094870743334, bias: -0.21644594324132527}
      inter_leg: {phi_t_st: 0.15364492660703014, phi_il: 0.050289687542380626, phi_k_st: 0.025335479504175293, phi_k_sw: -0.04644625631830063, phi_a_st: 0.01961696180408597, dphi_il: -0.2600243111465551, bias: 0.7288831876432067}
      stance_knee: {phi_k_st: -0.1094980577185892, dphi_k_st: 0.04949845369623879, bias: 0.10819682263084053}
      swing_knee: {phi_k_sw: 0.097741166534326, dphi_k_sw: -0.06972934861744808, bias: -0.07742111394312072}
      stance_ankle: {phi_b: -0.033566941365562736, phi_k_st: -0.051771810315725336, phi_a_st: 0.16466649059940722, phi_a_sw: 0.1133968002855387, dphi_t_st: 0.029966878651132983, dphi_il: 0.06327047631962099, dphi_k_st: -0.15531435947489647, dphi_a_st: -0.003970446299755068, dphi_a_sw: 0.04452848209907653, bias: -0.41083078782260846}
      swing_ankle: {phi_a_sw: -0.03905649984605629, dphi_a_sw: 0.04437943563454079, bias: -0.029473619250575886}
      hip_adduction: {phi_a_st: 0.014990853175437453, dphi_a_st: 0.08686644298295478, phi_roll: -0.025759186564211906, phi_yaw: -0.052848240260746665, phi_add: 0.04578795173385926, dphi_roll: 0.26504776893869814, dphi_yaw: 0.06898853424260276, dphi_add: 0.0162814594205051, bias: 0.17285020829104966}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313871714588178, inter_leg: 1.103775287389847, stance_knee: 0.997499288073913, swing_knee: 1.0608411360580623, stance_ankle: 0.9613056821949675, swing_ankle: 0.9752892794641027, hip_adduction: 1.0096775927580754}
    pd_gains:
      upper_body: {kp: 36.83574347194618, kd: 1.0731999942945667}
      inter_leg: {kp: 28.07374152099251, kd: 0.24886783992512007}
      stance_knee: {kp: 39.636606314994, kd: 1.2966537639666806}
      swing_knee: {kp: 2.6889554523481403, kd: 0.0642045341111853}
      stance_ankle: {kp: 34.39285513952467, kd: 0.4621678934693117}
      swing_ankle: {kp: 6.682476827002073, kd: 0.41180461770647736}
      hip_adduction: {kp: 15.558333925654196, kd: 1.1067538471258347}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15212135885416753, phi_a_st: 0.09251009696020845, dphi_b: -0.14860931182773962, dphi_k_st: 0.0740358901396223, dphi_k_sw: 0.10885241722662435, dphi_a_st: -0.08005822746258584, bias: -0.23709611266793473}
      inter_leg: {phi_t_st: 0.15775169965809202, phi_il: 0.05449480710282543, phi_k_st: 0.026693460045803558, phi_k_sw: -0.07734418610118839, phi_a_st: 0.027661050149662778, dphi_il: -0.23730326765661788, bias: 0.7142063291026833}
      stance_knee: {phi_k_st: -0.13012453993903034, dphi_k_st: 0.022156273484044996, bias: 0.13189504851178366}
      swing_knee: {phi_k_sw: 0.09029307015222418, dphi_k_sw: -0.006666578865421658, bias: -0.09493500046847941}
      stance_ankle: {phi_b: -0.00680311096808477, phi_k_st: -0.0644569881723703, phi_a_st: 0.1325181351464714, phi_a_sw: 0.12567264454490512, dphi_t_st: 0.0335063627902459, dphi_il: 0.05103054626265049, dphi_k_st: -0.16024412442723088, dphi_a_st: 0.0012018617757631632, dphi_a_sw: 0.043637644986196385, bias: -0.39687636038628477}
      swing_ankle: {phi_a_sw: -0.0616086742334384, dphi_a_sw: 0.06498042567115701, bias: -0.02690580716688336}
      hip_adduction: {phi_a_st: 0.0682423928235435, dphi_a_st: 0.1202416762122135, phi_roll: -0.0004264653833049437, phi_yaw: -0.08837768184889173, phi_add: 0.055721020356028994, dphi_roll: 0.3140946400020922, dphi_yaw: 0.07330569800810711, dphi_add: 0.057625186323675706, bias: 0.1616708389084224}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.924393932829137, inter_leg: 1.1271262681062373, stance_knee: 1.014963259359213, swing_knee: 1.0514896350394973, stance_ankle: 0.9728883238442367, swing_ankle: 0.9741885276445605, hip_adduction: 1.0144699016592549}
    pd_gains:
      upper_body: {kp: 36.84742336151531, kd: 1.0769257096737053}
      inter_leg: {kp: 28.09832495690069, kd: 0.2640072612317021}
      stance_knee: {kp: 39.650424759796586, kd: 1.293509226851056}
      swing_knee: {kp: 2.6859034483651936, kd: 0.059356509084737386}
      stance_ankle: {kp: 34.426058031624756, kd: 0.46622612859975937}
      swing_ankle: {kp: 6.703330883906327, kd: 0.43486339492761933}
      hip_adduction: {kp: 15.594245946658162, kd: 1.124138840840527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12234910464037706, phi_a_st: 0.08062828325104454, dphi_b: -0.14508946852308735, dphi_k_st: 0.08237680470592346, dphi_k_sw: 0.09375489564993868, dphi_a_st: -0.054058394664969416, bias: -0.24816045019367525}
      inter_leg: {phi_t_st: 0.1482158557254532, phi_il: 0.08340857109452147, phi_k_st: 0.019315435412587706, phi_k_sw: -0.07882924336066097, phi_a_st: 0.007989374878310668, dphi_il: -0.2505162231479798, bias: 0.708452001139403}
      stance_knee: {phi_k_st: -0.13737199144717907, dphi_k_st: 0.025900790667084835, bias: 0.10785713251882437}
      swing_knee: {phi_k_sw: 0.08715934258437076, dphi_k_sw: -0.08311604992100403, bias: -0.09312660621387889}
      stance_ankle: {phi_b: -0.039056798436912496, phi_k_st: -0.05213139040358562, phi_a_st: 0.1567784363509557, phi_a_sw: 0.1270961282300219, dphi_t_st: 0.05611292807850489, dphi_il: 0.07742519163898623, dphi_k_st: -0.18687511840748242, dphi_a_st: -0.02781950828029196, dphi_a_sw: 0.07217246615884644, bias: -0.4247873438133578}
      swing_ankle: {phi_a_sw: -0.046410336945577876, dphi_a_sw: 0.03582125064360494, bias: -0.009597804076399463}
      hip_adduction: {phi_a_st: 0.06770252686003615, dphi_a_st: 0.03540176402701631, phi_roll: -0.013394166160636966, phi_yaw: -0.09001922887361027, phi_add: 0.09473572309527312, dphi_roll: 0.3004204338457266, dphi_yaw: 0.0675111397100857, dphi_add: 0.04139046093164189, bias: 0.1700770217797482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938116245088944, inter_leg: 1.1468557988092518, stance_knee: 1.0030967062530445, swing_knee: 1.0457214178925314, stance_ankle: 0.965818934963329, swing_ankle: 0.9761512080488298, hip_adduction: 1.0162329359864708}
    pd_gains:
      upper_body: {kp: 36.83597661899918, kd: 1.0971313035935373}
      inter_leg: {kp: 28.02494720046073, kd: 0.26926163016502036}
      stance_knee: {kp: 39.6353812892814, kd: 1.2684396996438967}
      swing_knee: {kp: 2.6728548902678297, kd: 0.062392985481109206}
      stance_ankle: {kp: 34.429618161959006, kd: 0.44300860517568297}
      swing_ankle: {kp: 6.709956270715725, kd: 0.4272894873846399}
      hip_adduction: {kp: 15.553876018867792, kd: 1.0710281182075416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1345497821910349, phi_a_st: 0.06308492322103679, dphi_b: -0.1165781683567092, dphi_k_st: 0.041621314053829295, dphi_k_sw: 0.10413170466272686, dphi_a_st: -0.06559914187847064, bias: -0.20740774472062304}
      inter_leg: {phi_t_st: 0.1304643380187152, phi_il: 0.06460191777527408, phi_k_st: 0.030063205665758336, phi_k_sw: -0.08033707689797519, phi_a_st: 0.01907469485970196, dphi_il: -0.23198883546751556, bias: 0.7262692109827562}
      stance_knee: {phi_k_st: -0.1269899051152942, dphi_k_st: 0.00566799004630027, bias: 0.12462112662043404}
      swing_knee: {phi_k_sw: 0.09730617273800245, dphi_k_sw: -0.01806343889225627, bias: -0.08761720500030154}
      stance_ankle: {phi_b: -0.008524808255994306, phi_k_st: -0.06031539908996257, phi_a_st: 0.17527357372743216, phi_a_sw: 0.1346674305493038, dphi_t_st: 0.04877262171329153, dphi_il: 0.0684947148069467, dphi_k_st: -0.14424791352944288, dphi_a_st: 0.024610228929630107, dphi_a_sw: 0.054603538097439765, bias: -0.4060180908578768}
      swing_ankle: {phi_a_sw: -0.05079333700239146, dphi_a_sw: 0.04942853766863345, bias: -0.017261408198342244}
      hip_adduction: {phi_a_st: 0.06307849103532, dphi_a_st: 0.06267698560263125, phi_roll: -0.033759528208471036, phi_yaw: -0.09947783542747315, phi_add: 0.11377534337221443, dphi_roll: 0.3003420747005326, dphi_yaw: 0.0457076444483463, dphi_add: 0.033467711618658885, bias: 0.17197708288166833}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379727962282033, inter_leg: 1.1475979832068337, stance_knee: 0.9873121545453786, swing_knee: 1.0270275228372152, stance_ankle: 0.988492117514984, swing_ankle: 0.9942364470103925, hip_adduction: 1.0722238508873259}
    pd_gains:
      upper_body: {kp: 36.855094075806875, kd: 1.0914477250002783}
      inter_leg: {kp: 28.07418349666701, kd: 0.23849452866132415}
      stance_knee: {kp: 39.59615259114734, kd: 1.2916141121633251}
      swing_knee: {kp: 2.669606380456408, kd: 0.08387608386098389}
      stance_ankle: {kp: 34.39390279067578, kd: 0.42013315164306947}
      swing_ankle: {kp: 6.678379480069813, kd: 0.4530305733909828}
      hip_adduction: {kp: 15.58170202750895, kd: 1.0783818219309385}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13028511917477714, phi_a_st: 0.07378951722808873, dphi_b: -0.1417269615462877, dphi_k_st: 0.06854398791073765, dphi_k_sw: 0.099864036778984, dphi_a_st: -0.07690213060297897, bias: -0.220816772780811}
      inter_leg: {phi_t_st: 0.16076544876740392, phi_il: 0.07017648669250011, phi_k_st: 0.022619526484205416, phi_k_sw: -0.07109751758504591, phi_a_st: 0.029045286179230023, dphi_il: -0.27474230078995693, bias: 0.7090458853783548}
      stance_knee: {phi_k_st: -0.15479894606348066, dphi_k_st: 0.07603605764617466, bias: 0.10768174022317781}
      swing_knee: {phi_k_sw: 0.0966185791002437, dphi_k_sw: -0.05005501516533017, bias: -0.1262657669536164}
      stance_ankle: {phi_b: -0.026619768993044118, phi_k_st: -0.07524907701184802, phi_a_st: 0.15786489659602723, phi_a_sw: 0.1086886993612126, dphi_t_st: 0.04215521881671637, dphi_il: 0.08021341665590388, dphi_k_st: -0.18875279514444587, dphi_a_st: -0.0047019372507761895, dphi_a_sw: 0.0552100196371635, bias: -0.41807964840156797}
      swing_ankle: {phi_a_sw: -0.09863572105044023, dphi_a_sw: 0.06519422098861608, bias: -0.02221246411248147}
      hip_adduction: {phi_a_st: 0.07402888152179436, dphi_a_st: 0.03635153456235772, phi_roll: -0.014518278318418813, phi_yaw: -0.09184472845034103, phi_add: 0.1128588105131953, dphi_roll: 0.3145770272253273, dphi_yaw: 0.06522722607822162, dphi_add: 0.07154604353005356, bias: 0.15824409430291778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9605066521553134, inter_leg: 1.1391581715235686, stance_knee: 0.9926991954501473, swing_knee: 1.0438321526571246, stance_ankle: 0.9659848719806566, swing_ankle: 0.9962382242197111, hip_adduction: 1.0056825859286584}
    pd_gains:
      upper_body: {kp: 36.82667017150023, kd: 1.0883365199397381}
      inter_leg: {kp: 28.023757817435193, kd: 0.26015493470143775}
      stance_knee: {kp: 39.60724656023777, kd: 1.2682355704970385}
      swing_knee: {kp: 2.668405859914064, kd: 0.08671587913997165}
      stance_ankle: {kp: 34.42893781583232, kd: 0.44108109887447317}
      swing_ankle: {kp: 6.690660883285847, kd: 0.4769004457698038}
      hip_adduction: {kp: 15.617175359848355, kd: 1.082667769616317}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.160251469067333, phi_a_st: 0.07895539568817929, dphi_b: -0.16068891993381204, dphi_k_st: 0.0812130586607152, dphi_k_sw: 0.08669475167428832, dphi_a_st: -0.0682850433797229, bias: -0.24077740543876938}
      inter_leg: {phi_t_st: 0.17828074991250337, phi_il: 0.06668846383383295, phi_k_st: 0.030882387247702578, phi_k_sw: -0.07686406914357935, phi_a_st: 0.02725286863666241, dphi_il: -0.2420241097171128, bias: 0.7028023932233155}
      stance_knee: {phi_k_st: -0.1241208998062874, dphi_k_st: 0.013727952612836129, bias: 0.11800424365142566}
      swing_knee: {phi_k_sw: 0.09843347330652619, dphi_k_sw: -0.0224869764043449, bias: -0.08204429236769152}
      stance_ankle: {phi_b: 0.002603313240631188, phi_k_st: -0.0753903581518153, phi_a_st: 0.15429287687742083, phi_a_sw: 0.12652203489146768, dphi_t_st: 0.04464950601537801, dphi_il: 0.06229023331101965, dphi_k_st: -0.15282138846124224, dphi_a_st: -0.007006632820577162, dphi_a_sw: 0.0560452269845155, bias: -0.41078354248456245}
      swing_ankle: {phi_a_sw: -0.04720478261763987, dphi_a_sw: 0.05969322646683423, bias: -0.036940590331181515}
      hip_adduction: {phi_a_st: 0.08428619455693076, dphi_a_st: 0.06209227044747173, phi_roll: -0.008041239498144382, phi_yaw: -0.07529190853782897, phi_add: 0.07150478025875048, dphi_roll: 0.30042896261705343, dphi_yaw: 0.07330897011150955, dphi_add: 0.0225739619293584, bias: 0.17565841282974454}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9668819048583955, inter_leg: 1.1389471793834105, stance_knee: 0.9919698594124462, swing_knee: 1.060335550511938, stance_ankle: 1.0144344326266197, swing_ankle: 0.985979811975462, hip_adduction: 1.0190017482437}
    pd_gains:
      upper_body: {kp: 36.828387518211656, kd: 1.107775628062245}
      inter_leg: {kp: 28.016158436588864, kd: 0.25429253377965233}
      stance_knee: {kp: 39.613418042300125, kd: 1.2590835356955075}
      swing_knee: {kp: 2.6777111587990228, kd: 0.08141218025340795}
      stance_ankle: {kp: 34.443899998133276, kd: 0.4439189813180109}
      swing_ankle: {kp: 6.680651911980057, kd: 0.4638766874486318}
      hip_adduction: {kp: 15.62172013389999, kd: 1.1102859233291882}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12483245804047655, phi_a_st: 0.04316334323127765, dphi_b: -0.14371551780764188, dphi_k_st: 0.05749561570177676, dphi_k_sw: 0.10045827992672691, dphi_a_st: -0.09012651564538994, bias: -0.2403079475294513}
      inter_leg: {phi_t_st: 0.16448396989219452, phi_il: 0.059221618613679916, phi_k_st: 0.035290297749626394, phi_k_sw: -0.07254804048708938, phi_a_st: 0.04426113957908167, dphi_il: -0.2464837155295402, bias: 0.7063342977077808}
      stance_knee: {phi_k_st: -0.1294680188679703, dphi_k_st: 0.025777769592799624, bias: 0.12072871238242934}
      swing_knee: {phi_k_sw: 0.08747998725688985, dphi_k_sw: -0.004460787906045995, bias: -0.09369071481614552}
      stance_ankle: {phi_b: -0.023165021000923942, phi_k_st: -0.07158357955180114, phi_a_st: 0.1707167237116308, phi_a_sw: 0.12186826427532464, dphi_t_st: 0.03821734609423907, dphi_il: 0.06903796757476686, dphi_k_st: -0.15947356394871243, dphi_a_st: -0.019253831332589524, dphi_a_sw: 0.05786638840009347, bias: -0.4067521203843694}
      swing_ankle: {phi_a_sw: -0.0413131522956028, dphi_a_sw: 0.02354545290878395, bias: -0.03855360895704251}
      hip_adduction: {phi_a_st: 0.06163902667722271, dphi_a_st: 0.05004086083649566, phi_roll: -0.014250647000458022, phi_yaw: -0.06835942734252545, phi_add: 0.0730991267279205, dphi_roll: 0.285077596338746, dphi_yaw: 0.07172750309354861, dphi_add: 0.033275436794688175, bias: 0.17739944025145643}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9003083795558546, inter_leg: 1.1157441846421592, stance_knee: 0.9787268739035543, swing_knee: 1.069351142115224, stance_ankle: 0.9974156978054516, swing_ankle: 0.9882894917902496, hip_adduction: 1.023597855766869}
    pd_gains:
      upper_body: {kp: 36.84240131922949, kd: 1.0757764336349087}
      inter_leg: {kp: 28.06777226159078, kd: 0.2532428280266098}
      stance_knee: {kp: 39.648581194243114, kd: 1.2672516026351894}
      swing_knee: {kp: 2.676010677318716, kd: 0.06904811882035407}
      stance_ankle: {kp: 34.44747532610293, kd: 0.46969228010817893}
      swing_ankle: {kp: 6.678541050368872, kd: 0.44508210367594103}
      hip_adduction: {kp: 15.582925102150721, kd: 1.1133518197455523}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13291457756740183, phi_a_st: 0.09875991747418084, dphi_b: -0.10031428090981047, dphi_k_st: 0.08149287046769116, dphi_k_sw: 0.10746768021624753, dphi_a_st: -0.06874684297607055, bias: -0.23040987163421053}
      inter_leg: {phi_t_st: 0.17880373915307854, phi_il: 0.09434401798769196, phi_k_st: 0.009858995865479116, phi_k_sw: -0.057347792048286876, phi_a_st: -0.01812727234067987, dphi_il: -0.2732968956178732, bias: 0.7223194200301172}
      stance_knee: {phi_k_st: -0.13586369480623137, dphi_k_st: 0.03612329856716723, bias: 0.13214256922775977}
      swing_knee: {phi_k_sw: 0.0841213529917954, dphi_k_sw: -0.08317086753879863, bias: -0.11041602528664421}
      stance_ankle: {phi_b: -0.03158391484338507, phi_k_st: -0.05564262085814145, phi_a_st: 0.17028925615436835, phi_a_sw: 0.14353939290784348, dphi_t_st: 0.07335465952757418, dphi_il: 0.04705656530462399, dphi_k_st: -0.17464558012941475, dphi_a_st: 0.016620629279487525, dphi_a_sw: 0.05568115916978327, bias: -0.41657852469762213}
      swing_ankle: {phi_a_sw: -0.09952612881601011, dphi_a_sw: 0.06922071547273563, bias: -0.037955822769537705}
      hip_adduction: {phi_a_st: 0.02839307027417547, dphi_a_st: 0.07862844613401913, phi_roll: 2.257450296073299e-05, phi_yaw: -0.048019862380889795, phi_add: 0.09075297940239045, dphi_roll: 0.2671955369687004, dphi_yaw: 0.04653698456356083, dphi_add: 0.007967694174222429, bias: 0.15621608459566033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9372925151793786, inter_leg: 1.1338112490036016, stance_knee: 0.9735367261931175, swing_knee: 1.052060311291791, stance_ankle: 0.9878421143552734, swing_ankle: 0.9853863187459845, hip_adduction: 1.0724909668799807}
    pd_gains:
      upper_body: {kp: 36.85730360177991, kd: 1.092541468922759}
      inter_leg: {kp: 28.086267590787937, kd: 0.2540148356105996}
      stance_knee: {kp: 39.59233520320503, kd: 1.2909922395987707}
      swing_knee: {kp: 2.686633770401579, kd: 0.07195171047805711}
      stance_ankle: {kp: 34.426414275458086, kd: 0.4664923054958425}
      swing_ankle: {kp: 6.704457477756337, kd: 0.44387918048616837}
      hip_adduction: {kp: 15.562024841647322, kd: 1.0841966555679632}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13778332470930846, phi_a_st: 0.0766566637460163, dphi_b: -0.11479624510626078, dphi_k_st: 0.06111665724630827, dphi_k_sw: 0.10013074411964004, dphi_a_st: -0.07369553521117606, bias: -0.20339356707943965}
      inter_leg: {phi_t_st: 0.14337942200828976, phi_il: 0.05783316141633589, phi_k_st: 0.014417713522338319, phi_k_sw: -0.06725120660567475, phi_a_st: 0.001993394516839409, dphi_il: -0.2457486171770995, bias: 0.7224098345864913}
      stance_knee: {phi_k_st: -0.1256875245758529, dphi_k_st: 0.07250151041621454, bias: 0.11252978126746217}
      swing_knee: {phi_k_sw: 0.09230268930930047, dphi_k_sw: -0.06769462392734027, bias: -0.09328535745538649}
      stance_ankle: {phi_b: -0.02296511026067132, phi_k_st: -0.05099280348493991, phi_a_st: 0.14829224238120783, phi_a_sw: 0.11762539975935835, dphi_t_st: 0.05650896901872805, dphi_il: 0.06555260083262306, dphi_k_st: -0.15075283094458675, dphi_a_st: -0.0029277365120555844, dphi_a_sw: 0.03714329402258604, bias: -0.39784388343696775}
      swing_ankle: {phi_a_sw: -0.09819420331614137, dphi_a_sw: 0.0667477529555045, bias: -0.027138506272530793}
      hip_adduction: {phi_a_st: 0.07025299257385917, dphi_a_st: 0.04122457959902996, phi_roll: -0.011304295186501036, phi_yaw: -0.07723098938473129, phi_add: 0.09705880301924467, dphi_roll: 0.31308787762066015, dphi_yaw: 0.061630603364187284, dphi_add: 0.06689725819399457, bias: 0.16487170594774334}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.94907818584326, inter_leg: 1.1317507784670964, stance_knee: 1.0005402975114277, swing_knee: 1.0377861314323813, stance_ankle: 0.9992710323144774, swing_ankle: 0.9855259554355953, hip_adduction: 1.0239253078384005}
    pd_gains:
      upper_body: {kp: 36.84555611961163, kd: 1.0939176111157685}
      inter_leg: {kp: 28.080974774135793, kd: 0.24871398100650688}
      stance_knee: {kp: 39.62581278351971, kd: 1.256343607984056}
      swing_knee: {kp: 2.6857100736438184, kd: 0.08183226117002819}
      stance_ankle: {kp: 34.45594982023461, kd: 0.46244900471982825}
      swing_ankle: {kp: 6.675992992091235, kd: 0.4419533312479472}
      hip_adduction: {kp: 15.579494775574126, kd: 1.1165278305191106}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1363370730181879, phi_a_st: 0.08311206223512513, dphi_b: -0.10738177798304646, dphi_k_st: 0.07794331818992223, dphi_k_sw: 0.11033120815341828, dphi_a_st: -0.1167375410591766, bias: -0.22553351593059687}
      inter_leg: {phi_t_st: 0.1806277558479109, phi_il: 0.05932904528865762, phi_k_st: 0.0234997358918308, phi_k_sw: -0.05843278986128691, phi_a_st: 0.01749939117947182, dphi_il: -0.23180239966647345, bias: 0.7048477032141766}
      stance_knee: {phi_k_st: -0.12953333314732932, dphi_k_st: 0.016254489174763645, bias: 0.12842666030602778}
      swing_knee: {phi_k_sw: 0.07681825001523042, dphi_k_sw: -0.07060512135989232, bias: -0.07255330291940967}
      stance_ankle: {phi_b: -0.006021854882754722, phi_k_st: -0.04739642606915135, phi_a_st: 0.1698159050647512, phi_a_sw: 0.14862309487601874, dphi_t_st: 0.022823844406614134, dphi_il: 0.07724093396364466, dphi_k_st: -0.17930566769308773, dphi_a_st: 0.0004904899664566209, dphi_a_sw: 0.052302414827382245, bias: -0.395419226835003}
      swing_ankle: {phi_a_sw: -0.04785407564825716, dphi_a_sw: 0.01904845372578507, bias: -0.0286665114936567}
      hip_adduction: {phi_a_st: 0.07697554879439822, dphi_a_st: 0.06303953402947157, phi_roll: -0.009956721470157482, phi_yaw: -0.08368012013552795, phi_add: 0.11147619107634878, dphi_roll: 0.3068567622409068, dphi_yaw: 0.05844921583303963, dphi_add: 0.06173640728769614, bias: 0.16594781244427836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163136732708349, inter_leg: 1.1342633939562068, stance_knee: 1.0318022824791844, swing_knee: 1.0477998894491611, stance_ankle: 1.019045619043132, swing_ankle: 1.0037123959678433, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.85616633392153, kd: 1.0999289496503555}
      inter_leg: {kp: 28.064165731281637, kd: 0.26458609777278413}
      stance_knee: {kp: 39.6098760575557, kd: 1.260383246156625}
      swing_knee: {kp: 2.6904384646232424, kd: 0.08663285284892745}
      stance_ankle: {kp: 34.4454902651479, kd: 0.44943753991756263}
      swing_ankle: {kp: 6.697593927882925, kd: 0.4241920534690935}
      hip_adduction: {kp: 15.584505919043123, kd: 1.12496034717609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14212957765777884, phi_a_st: 0.07233813067340372, dphi_b: -0.1247190340080371, dphi_k_st: 0.039304079147168075, dphi_k_sw: 0.10374527351709996, dphi_a_st: -0.06429604886662676, bias: -0.20971865262323694}
      inter_leg: {phi_t_st: 0.13277097567439766, phi_il: 0.057002646695339915, phi_k_st: 0.00573641398646044, phi_k_sw: -0.0514074058152653, phi_a_st: 0.009311755003510105, dphi_il: -0.23648077884364205, bias: 0.7298204360026707}
      stance_knee: {phi_k_st: -0.13345392683602897, dphi_k_st: 0.07428408224019213, bias: 0.11917482104864677}
      swing_knee: {phi_k_sw: 0.08712148436693236, dphi_k_sw: -0.07275307742809227, bias: -0.13638705343810767}
      stance_ankle: {phi_b: -0.01579741794046705, phi_k_st: -0.05811374724686153, phi_a_st: 0.18296856145184998, phi_a_sw: 0.14984413486107806, dphi_t_st: 0.02563019065625746, dphi_il: 0.0785839086055295, dphi_k_st: -0.15236871098241683, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.0631490402014736, bias: -0.41179779353765367}
      swing_ankle: {phi_a_sw: -0.050173381433293, dphi_a_sw: 0.021952340164438557, bias: -0.03108931357484736}
      hip_adduction: {phi_a_st: 0.07685612239801501, dphi_a_st: 0.06026793024096045, phi_roll: -0.03925780585582193, phi_yaw: -0.09281009705360177, phi_add: 0.03235505240198009, dphi_roll: 0.29463979686515585, dphi_yaw: 0.06624456680728075, dphi_add: 0.061369628933269485, bias: 0.1676027468309421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9378642029313453, inter_leg: 1.1330259556698505, stance_knee: 0.9780022520486349, swing_knee: 1.0434244572410165, stance_ankle: 0.9991724934286912, swing_ankle: 0.9841581394691744, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0869838997179222}
      inter_leg: {kp: 28.068519528161136, kd: 0.25917140111935516}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.6823967200415884, kd: 0.07096442810456441}
      stance_ankle: {kp: 34.44261140782621, kd: 0.46644011635261856}
      swing_ankle: {kp: 6.690344229094102, kd: 0.4446927708144312}
      hip_adduction: {kp: 15.578361075359194, kd: 1.118475314104129}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.09722690500129182, dphi_b: -0.1017523727382772, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.06704485772589958, bias: -0.2167791865842635}
      inter_leg: {phi_t_st: 0.1797372126948297, phi_il: 0.08633459747310256, phi_k_st: 0.017234456533168817, phi_k_sw: -0.04962659127575883, phi_a_st: 0.013296585933702205, dphi_il: -0.24835986828127482, bias: 0.717629607761598}
      stance_knee: {phi_k_st: -0.1354445322378409, dphi_k_st: 0.046227326214748767, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.08926375722547683, dphi_k_sw: -0.07195300327903316, bias: -0.1043855316024997}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.05106935087564013, phi_a_st: 0.1651952784159432, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.03676397702106543, dphi_il: 0.04860229256913459, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.0031712893658247575, dphi_a_sw: 0.04743852577716944, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.04038674355262077, dphi_a_sw: 0.0656590333654169, bias: -0.03477565482589817}
      hip_adduction: {phi_a_st: 0.00795980745782095, dphi_a_st: 0.08951643847554341, phi_roll: -0.027571652981323757, phi_yaw: -0.05363250562992713, phi_add: 0.04828380424143457, dphi_roll: 0.26293269719570955, dphi_yaw: 0.06826211602406924, dphi_add: 0.013283692097315048, bias: 0.1542188604994571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9132446767416362, inter_leg: 1.123053068521336, stance_knee: 0.9992262967612797, swing_knee: 1.035616430529728, stance_ankle: 0.9957781252446319, swing_ankle: 0.9869752904817716, hip_adduction: 1.0061171542758127}
    pd_gains:
      upper_body: {kp: 36.83292160375522, kd: 1.0857879150362566}
      inter_leg: {kp: 28.081568265605434, kd: 0.2539093213334537}
      stance_knee: {kp: 39.59287867435303, kd: 1.2747077779754592}
      swing_knee: {kp: 2.6888799480947996, kd: 0.07001358829028716}
      stance_ankle: {kp: 34.41316567140791, kd: 0.4432827642569728}
      swing_ankle: {kp: 6.684601436327763, kd: 0.4302356298373197}
      hip_adduction: {kp: 15.55271508483023, kd: 1.0909867100914892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13215545930852388, phi_a_st: 0.08425703575916392, dphi_b: -0.12179916139106493, dphi_k_st: 0.06252791161279497, dphi_k_sw: 0.10200281541892389, dphi_a_st: -0.06691164744721168, bias: -0.22486998662831736}
      inter_leg: {phi_t_st: 0.1428780048100324, phi_il: 0.06802496593714584, phi_k_st: 0.00816397985313512, phi_k_sw: -0.07612140819998252, phi_a_st: 0.018469684797605853, dphi_il: -0.25427987310343664, bias: 0.7269313360802268}
      stance_knee: {phi_k_st: -0.10970983143274177, dphi_k_st: 0.06543774152222935, bias: 0.1065316850612278}
      swing_knee: {phi_k_sw: 0.1070778896152721, dphi_k_sw: -0.055570452778334, bias: -0.08859271732687879}
      stance_ankle: {phi_b: -0.035895404435690885, phi_k_st: -0.05279276503938059, phi_a_st: 0.15645068899946324, phi_a_sw: 0.12841790089100874, dphi_t_st: 0.06230573932823473, dphi_il: 0.0669613676993309, dphi_k_st: -0.1531445387441751, dphi_a_st: -0.019369289567241373, dphi_a_sw: 0.04429075272618652, bias: -0.41389143223414515}
      swing_ankle: {phi_a_sw: -0.09080191395604756, dphi_a_sw: 0.05675334924762336, bias: -0.02200809616464127}
      hip_adduction: {phi_a_st: 0.06431195860896897, dphi_a_st: 0.03708507282674426, phi_roll: -0.0024683648786176992, phi_yaw: -0.08921822705742008, phi_add: 0.11586310488472605, dphi_roll: 0.3006618182646628, dphi_yaw: 0.06648931682819938, dphi_add: 0.052494150616095074, bias: 0.17122731485854428}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9684482141445931, inter_leg: 1.1355444111726147, stance_knee: 0.9904177095865517, swing_knee: 1.0438733188036262, stance_ankle: 1.0176469972355624, swing_ankle: 0.9897076692672313, hip_adduction: 1.0036557182804302}
    pd_gains:
      upper_body: {kp: 36.832215912025674, kd: 1.0911352029999846}
      inter_leg: {kp: 28.034074998369206, kd: 0.26385894100710033}
      stance_knee: {kp: 39.60684881631275, kd: 1.2686411596485312}
      swing_knee: {kp: 2.673176681094333, kd: 0.0908729709099869}
      stance_ankle: {kp: 34.43079360468134, kd: 0.43958533136606}
      swing_ankle: {kp: 6.691252636584772, kd: 0.45322327863171147}
      hip_adduction: {kp: 15.61799230713443, kd: 1.0843109799387323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1595558844366907, phi_a_st: 0.07164345239790475, dphi_b: -0.16082067375388498, dphi_k_st: 0.06536347329791974, dphi_k_sw: 0.10063338565716705, dphi_a_st: -0.0620904313091677, bias: -0.23763422482011382}
      inter_leg: {phi_t_st: 0.1771022864661342, phi_il: 0.05937992641837353, phi_k_st: 0.03888531284618384, phi_k_sw: -0.06689247260465629, phi_a_st: 0.005967054742667176, dphi_il: -0.2408248984634422, bias: 0.709383452625257}
      stance_knee: {phi_k_st: -0.12276643917338038, dphi_k_st: 0.02405076664599736, bias: 0.13451276078220034}
      swing_knee: {phi_k_sw: 0.09688522410726487, dphi_k_sw: -0.012101114611350999, bias: -0.07617147535732699}
      stance_ankle: {phi_b: -0.023094889399499892, phi_k_st: -0.06790212269425036, phi_a_st: 0.1697085635193521, phi_a_sw: 0.14545790030796704, dphi_t_st: 0.025055809538317937, dphi_il: 0.06278811084091225, dphi_k_st: -0.18791722398796742, dphi_a_st: -0.01809292813530696, dphi_a_sw: 0.053770081847533624, bias: -0.4048086103038043}
      swing_ankle: {phi_a_sw: -0.05232778064571028, dphi_a_sw: 0.049690726998165034, bias: -0.03276269666735213}
      hip_adduction: {phi_a_st: 0.0809921652503876, dphi_a_st: 0.06253240282875926, phi_roll: -0.007422340129154147, phi_yaw: -0.09305329122097425, phi_add: 0.062321915497560935, dphi_roll: 0.28106572977502986, dphi_yaw: 0.07129480004161744, dphi_add: 0.06413812175962938, bias: 0.14961246866120145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9336585537714643, inter_leg: 1.1364712977689737, stance_knee: 1.0110874949762167, swing_knee: 1.0518388502185618, stance_ankle: 1.0003095514155171, swing_ankle: 0.9857286013688548, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.8629275152582, kd: 1.0969909320031561}
      inter_leg: {kp: 28.076145313965775, kd: 0.27660236917065406}
      stance_knee: {kp: 39.60996082794882, kd: 1.2832084967567912}
      swing_knee: {kp: 2.687315750676011, kd: 0.07080876681385562}
      stance_ankle: {kp: 34.39177159504411, kd: 0.4439135088149514}
      swing_ankle: {kp: 6.681977068803735, kd: 0.4538276510436115}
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
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.05603178487616607, dphi_b: -0.15172383136201611, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.11508350114475129, dphi_a_st: -0.1174993174407409, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07443126655740619, phi_a_st: 0.030857673440857162, dphi_il: -0.23414679087889376, bias: 0.6990131835004837}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.027222436970987637, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08934383351802494, dphi_k_sw: -0.021210433771672872, bias: -0.08030335102719767}
      stance_ankle: {phi_b: -0.017917121445739915, phi_k_st: -0.05347594094915582, phi_a_st: 0.15323874347856817, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03297734786313355, dphi_il: 0.07398081024013498, dphi_k_st: -0.1567704749121028, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.39478971286881437}
      swing_ankle: {phi_a_sw: -0.04801268962053049, dphi_a_sw: 0.019998012714810998, bias: -0.03673094235301684}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.014670737550546903, phi_yaw: -0.08052673997595355, phi_add: 0.08762584636955073, dphi_roll: 0.29646554769219663, dphi_yaw: 0.05559934291379432, dphi_add: 0.027944475331798536, bias: 0.15673281730468935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.940087541483093, inter_leg: 1.1466044459232638, stance_knee: 0.9870594525847607, swing_knee: 1.063768398648916, stance_ankle: 0.9716154610103785, swing_ankle: 0.9903496445276059, hip_adduction: 1.0105475018846486}
    pd_gains:
      upper_body: {kp: 36.852190091238775, kd: 1.0602467741267256}
      inter_leg: {kp: 28.07030976622092, kd: 0.24821682275887563}
      stance_knee: {kp: 39.62034894151761, kd: 1.296240241546624}
      swing_knee: {kp: 2.723255316491914, kd: 0.05681087352561763}
      stance_ankle: {kp: 34.44583013345001, kd: 0.44831035368098565}
      swing_ankle: {kp: 6.680727814879972, kd: 0.4012849705402629}
      hip_adduction: {kp: 15.622415119170128, kd: 1.1021147339863095}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15301545354032373, phi_a_st: 0.059926506384288966, dphi_b: -0.15261878325976588, dphi_k_st: 0.0815855726468451, dphi_k_sw: 0.11669913954253618, dphi_a_st: -0.08831641327995349, bias: -0.23266463056392514}
      inter_leg: {phi_t_st: 0.16007917171195954, phi_il: 0.06554184760645546, phi_k_st: 0.02427086235135168, phi_k_sw: -0.06185139905613293, phi_a_st: 0.012487800370813078, dphi_il: -0.2510554043966007, bias: 0.7091925068236501}
      stance_knee: {phi_k_st: -0.11661964611224718, dphi_k_st: 0.028498494205192952, bias: 0.13078097434048705}
      swing_knee: {phi_k_sw: 0.0846101779772724, dphi_k_sw: -0.0347918258908605, bias: -0.08726834303256775}
      stance_ankle: {phi_b: -0.02355671410540422, phi_k_st: -0.058315799912010295, phi_a_st: 0.17783467524113358, phi_a_sw: 0.14025978707978098, dphi_t_st: 0.0330281631744188, dphi_il: 0.06933483785171915, dphi_k_st: -0.17147159120162822, dphi_a_st: -0.008306041789097794, dphi_a_sw: 0.041491642439703165, bias: -0.4186069627702005}
      swing_ankle: {phi_a_sw: -0.11913264125630453, dphi_a_sw: 0.048832145464070977, bias: -0.05895119874776458}
      hip_adduction: {phi_a_st: 0.07997835123811473, dphi_a_st: 0.11125848200719099, phi_roll: -0.019404458828241343, phi_yaw: -0.08515070416171976, phi_add: 0.060977100285927205, dphi_roll: 0.28830535344374203, dphi_yaw: 0.046513215519047274, dphi_add: 0.025929754687401444, bias: 0.17457312313686033}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.914293928680008, inter_leg: 1.1460559955293896, stance_knee: 1.034037325103549, swing_knee: 1.0594954875868576, stance_ankle: 1.0107626000722962, swing_ankle: 0.9931501380710154, hip_adduction: 1.0164742635546928}
    pd_gains:
      upper_body: {kp: 36.83983815190094, kd: 1.0979855888295094}
      inter_leg: {kp: 28.066493450986734, kd: 0.24082549516768997}
      stance_knee: {kp: 39.60529849905269, kd: 1.2683316607192483}
      swing_knee: {kp: 2.685513908443731, kd: 0.08593860449794365}
      stance_ankle: {kp: 34.469647868839466, kd: 0.44434853387862794}
      swing_ankle: {kp: 6.664063120365694, kd: 0.43857536810439673}
      hip_adduction: {kp: 15.584184168610692, kd: 1.1068321978019873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14101637486760518, phi_a_st: 0.06555830593957684, dphi_b: -0.11350194296359684, dphi_k_st: 0.056291494359060654, dphi_k_sw: 0.09624360432010015, dphi_a_st: -0.087521404363001, bias: -0.21832571271978732}
      inter_leg: {phi_t_st: 0.13073521070308905, phi_il: 0.055267236469781586, phi_k_st: 0.006466615263037492, phi_k_sw: -0.026495333324298532, phi_a_st: 0.011781283094087663, dphi_il: -0.23570390640815914, bias: 0.7224520168093664}
      stance_knee: {phi_k_st: -0.1369942114715049, dphi_k_st: 0.018450878597551717, bias: 0.12955910257993808}
      swing_knee: {phi_k_sw: 0.0958543279527248, dphi_k_sw: -0.07336933901351914, bias: -0.08115034272892245}
      stance_ankle: {phi_b: -0.016394851125657424, phi_k_st: -0.04706648483059662, phi_a_st: 0.16743388088380082, phi_a_sw: 0.14461594500772065, dphi_t_st: 0.03471533866478984, dphi_il: 0.07376981821014598, dphi_k_st: -0.16560311396791866, dphi_a_st: 0.01889983286474276, dphi_a_sw: 0.06503310968622847, bias: -0.41236883711184885}
      swing_ankle: {phi_a_sw: -0.046961721903875805, dphi_a_sw: 0.022919292719698132, bias: -0.006589464522680609}
      hip_adduction: {phi_a_st: 0.07967908526757776, dphi_a_st: 0.05397501948314685, phi_roll: -0.013014236265464005, phi_yaw: -0.09940345456873732, phi_add: 0.038346666086958865, dphi_roll: 0.2975798800817893, dphi_yaw: 0.052710878840882706, dphi_add: 0.055714424900919116, bias: 0.1701223298797315}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9138778478049326, inter_leg: 1.1059688668032082, stance_knee: 1.0031200404105454, swing_knee: 1.0586050738154609, stance_ankle: 0.9649186218255114, swing_ankle: 0.9741537262751274, hip_adduction: 1.0073797292339324}
    pd_gains:
      upper_body: {kp: 36.84222592130832, kd: 1.081405276935912}
      inter_leg: {kp: 28.080616068779882, kd: 0.24769848445537554}
      stance_knee: {kp: 39.64226653969573, kd: 1.293213123217537}
      swing_knee: {kp: 2.672054167186793, kd: 0.07612110188208475}
      stance_ankle: {kp: 34.39710301165168, kd: 0.45393039245257505}
      swing_ankle: {kp: 6.676413180951499, kd: 0.4118084030501116}
      hip_adduction: {kp: 15.56986529754372, kd: 1.116766072976096}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1429441646220964, phi_a_st: 0.09143128069979013, dphi_b: -0.14588651594156438, dphi_k_st: 0.06249417290721568, dphi_k_sw: 0.09662266855784328, dphi_a_st: -0.08843268921567501, bias: -0.23589417325437143}
      inter_leg: {phi_t_st: 0.15388696913005362, phi_il: 0.04994390474692493, phi_k_st: 0.036526185069270696, phi_k_sw: -0.07013298929280803, phi_a_st: 0.025703487744019454, dphi_il: -0.2437849716097278, bias: 0.7216953858181713}
      stance_knee: {phi_k_st: -0.13842768150508117, dphi_k_st: 0.01821257641611137, bias: 0.1410966664066087}
      swing_knee: {phi_k_sw: 0.07696668761873848, dphi_k_sw: -0.012033537582394952, bias: -0.08278997609922434}
      stance_ankle: {phi_b: -0.010660557006182937, phi_k_st: -0.06576165119811192, phi_a_st: 0.13314438603012804, phi_a_sw: 0.12320220031259305, dphi_t_st: 0.03244894268556771, dphi_il: 0.05165878218164144, dphi_k_st: -0.16594158371457385, dphi_a_st: -0.004324176102914157, dphi_a_sw: 0.05453309556720207, bias: -0.4023321147966818}
      swing_ankle: {phi_a_sw: -0.06035641166217334, dphi_a_sw: 0.05427817395796279, bias: -0.031265468366729894}
      hip_adduction: {phi_a_st: 0.08589623362310787, dphi_a_st: 0.12300841966818091, phi_roll: 0.002744633850808879, phi_yaw: -0.09183891521897784, phi_add: 0.05457522636287386, dphi_roll: 0.31766441795083505, dphi_yaw: 0.07163373216771662, dphi_add: 0.04919554753481969, bias: 0.15951274594865422}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320382276856584, inter_leg: 1.1464426577394184, stance_knee: 0.9846014969205953, swing_knee: 1.0533777739500834, stance_ankle: 1.0141374002945216, swing_ankle: 0.9585665221968321, hip_adduction: 0.9900990793908544}
    pd_gains:
      upper_body: {kp: 36.84808735783819, kd: 1.0698544842578697}
      inter_leg: {kp: 28.022581509863155, kd: 0.24194402376570456}
      stance_knee: {kp: 39.643818461088166, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.06788036054116127}
      stance_ankle: {kp: 34.471222577352655, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.682104815833047, kd: 0.4425994970458481}
      hip_adduction: {kp: 15.61915626899806, kd: 1.0877563040780422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.07228632803139164, dphi_b: -0.13618184426988691, dphi_k_st: 0.06862395673757846, dphi_k_sw: 0.10515111449158958, dphi_a_st: -0.06960950543054496, bias: -0.21652805337002767}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.06481019638936225, phi_k_st: 0.0213735070721882, phi_k_sw: -0.03569346209701401, phi_a_st: -0.009232921688723127, dphi_il: -0.2484064150296961, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.11636927735960137, dphi_k_st: 0.017799635841005097, bias: 0.11643020403830233}
      swing_knee: {phi_k_sw: 0.08990366631923069, dphi_k_sw: -0.07713800760739982, bias: -0.07648081573015898}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05888687962012085, phi_a_st: 0.16691182256594303, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.04488848231675763, dphi_il: 0.07514967289791359, dphi_k_st: -0.18592485121342459, dphi_a_st: -0.002847068178355168, dphi_a_sw: 0.04187683831461704, bias: -0.4138409735899465}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.023432669824138167, bias: -0.02000331832336079}
      hip_adduction: {phi_a_st: 0.07540976669202006, dphi_a_st: 0.04353548924740128, phi_roll: -0.014670737550546903, phi_yaw: -0.0886293391651904, phi_add: 0.09969850859106488, dphi_roll: 0.30263496066903595, dphi_yaw: 0.061451902589438515, dphi_add: 0.025436018580959893, bias: 0.1452978033518511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205292793510115, inter_leg: 1.1040712361085219, stance_knee: 0.978466632148446, swing_knee: 1.049334566493817, stance_ankle: 0.9769026770258628, swing_ankle: 0.9737994371584461, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.84907779375445, kd: 1.0944764448619024}
      inter_leg: {kp: 28.068834520384037, kd: 0.2588708976516259}
      stance_knee: {kp: 39.63062092779961, kd: 1.2937362732181912}
      swing_knee: {kp: 2.688072984540309, kd: 0.0729828629667894}
      stance_ankle: {kp: 34.431321326244834, kd: 0.4237316338942444}
      swing_ankle: {kp: 6.707187718468061, kd: 0.42647662469654335}
      hip_adduction: {kp: 15.566854997234769, kd: 1.1061027840846993}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1344527564229249, phi_a_st: 0.08906019108987916, dphi_b: -0.14909284114489135, dphi_k_st: 0.0741931040596444, dphi_k_sw: 0.10693364749423746, dphi_a_st: -0.07119343199208955, bias: -0.21333383875690667}
      inter_leg: {phi_t_st: 0.14343540557657133, phi_il: 0.06601612263308373, phi_k_st: 0.028586199027908783, phi_k_sw: -0.07300126826273834, phi_a_st: 0.007816777204442057, dphi_il: -0.2645413102998488, bias: 0.7149073246515973}
      stance_knee: {phi_k_st: -0.1347049325121713, dphi_k_st: 0.03867109710995513, bias: 0.12858828099070355}
      swing_knee: {phi_k_sw: 0.08914941433284816, dphi_k_sw: -0.07723795865025156, bias: -0.08258422909825182}
      stance_ankle: {phi_b: -0.031096180838755448, phi_k_st: -0.05953198070988021, phi_a_st: 0.169485183940158, phi_a_sw: 0.13434161839288095, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.15157332440755, dphi_a_st: 0.0005976650124524109, dphi_a_sw: 0.061453815958237866, bias: -0.40716671026083695}
      swing_ankle: {phi_a_sw: -0.11451559965828263, dphi_a_sw: 0.0408799475795161, bias: -0.014894660258359164}
      hip_adduction: {phi_a_st: 0.06745991846906613, dphi_a_st: 0.12261291802750995, phi_roll: -0.0337457490788104, phi_yaw: -0.0937993673235832, phi_add: 0.10520195254551573, dphi_roll: 0.29850381666711484, dphi_yaw: 0.050453559891114046, dphi_add: 0.043530080605622724, bias: 0.17032831239685756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302138136040554, inter_leg: 1.1013077861607636, stance_knee: 0.9820646747735007, swing_knee: 1.0195497547568397, stance_ankle: 0.993223741085394, swing_ankle: 0.9873992356552064, hip_adduction: 0.9899831303120675}
    pd_gains:
      upper_body: {kp: 36.86058913803763, kd: 1.080326475651708}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.64733677597884, kd: 1.295040256946789}
      swing_knee: {kp: 2.6751705268497563, kd: 0.05654727245548276}
      stance_ankle: {kp: 34.39296258741222, kd: 0.4419716799791134}
      swing_ankle: {kp: 6.67425712988213, kd: 0.44762629230440604}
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
      upper_body: {phi_b: 0.12900905216554956, phi_a_st: 0.08889479298125477, dphi_b: -0.12527338033569568, dphi_k_st: 0.08352920600275347, dphi_k_sw: 0.10882760859119632, dphi_a_st: -0.08783941526624611, bias: -0.23192189851072914}
      inter_leg: {phi_t_st: 0.14810593317623874, phi_il: 0.06638575976490825, phi_k_st: 0.023735247254923708, phi_k_sw: -0.06862534784501144, phi_a_st: 0.0043663714257278635, dphi_il: -0.2781545637176954, bias: 0.7238339211883725}
      stance_knee: {phi_k_st: -0.11167797393038635, dphi_k_st: 0.02155657975423344, bias: 0.12222670013676191}
      swing_knee: {phi_k_sw: 0.0944572348467697, dphi_k_sw: -0.06224476816322656, bias: -0.08378301646914918}
      stance_ankle: {phi_b: -0.027611443383551818, phi_k_st: -0.052694740120972, phi_a_st: 0.1954105469570285, phi_a_sw: 0.11225680340284923, dphi_t_st: 0.029306582001689074, dphi_il: 0.056455443612224036, dphi_k_st: -0.18192118664080859, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.041617968363023186, bias: -0.41026863145911613}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.05653452338371641, bias: -0.02580414757786151}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.12223256812915029, phi_roll: -0.025991671277551417, phi_yaw: -0.08998406565776206, phi_add: 0.049352025902512996, dphi_roll: 0.30748449484975504, dphi_yaw: 0.07355272200911159, dphi_add: 0.06684901516432568, bias: 0.16799966908344818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9204021165656224, inter_leg: 1.135824774573406, stance_knee: 1.011494133486984, swing_knee: 1.0545160787971648, stance_ankle: 0.9684334630858055, swing_ankle: 0.969610829700517, hip_adduction: 0.9970436952297665}
    pd_gains:
      upper_body: {kp: 36.85379963685524, kd: 1.098420183088455}
      inter_leg: {kp: 28.10290257030205, kd: 0.25871494786760174}
      stance_knee: {kp: 39.66125394276658, kd: 1.2860891744220813}
      swing_knee: {kp: 2.686966363312409, kd: 0.07081320374095668}
      stance_ankle: {kp: 34.438023238090814, kd: 0.42371067157560965}
      swing_ankle: {kp: 6.706718071415343, kd: 0.4218887865770408}
      hip_adduction: {kp: 15.574935735647333, kd: 1.1042406477803417}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15394794974092973, phi_a_st: 0.08697438011282406, dphi_b: -0.14856465587244524, dphi_k_st: 0.07379742837338533, dphi_k_sw: 0.10675949467038688, dphi_a_st: -0.05881549973425865, bias: -0.2376522941352253}
      inter_leg: {phi_t_st: 0.14170385553939466, phi_il: 0.06243569732182287, phi_k_st: 0.021477957492699176, phi_k_sw: -0.06885680593735599, phi_a_st: 0.033632856153639035, dphi_il: -0.26244537251752714, bias: 0.7300550012216201}
      stance_knee: {phi_k_st: -0.13555900109567579, dphi_k_st: 0.03696197809614713, bias: 0.07407482312371699}
      swing_knee: {phi_k_sw: 0.08385789826167894, dphi_k_sw: -0.0818175846581742, bias: -0.09049298183839473}
      stance_ankle: {phi_b: -0.045663726943289046, phi_k_st: -0.0429787085955001, phi_a_st: 0.1431923482242208, phi_a_sw: 0.1351199279073681, dphi_t_st: 0.04001098871595318, dphi_il: 0.04787742980229281, dphi_k_st: -0.13449537499651806, dphi_a_st: -0.016790395269903145, dphi_a_sw: 0.027274301450480064, bias: -0.407108209186993}
      swing_ankle: {phi_a_sw: -0.11371897518848105, dphi_a_sw: 0.043361087197965845, bias: -0.028925608372590592}
      hip_adduction: {phi_a_st: 0.07064224339718486, dphi_a_st: 0.03745021768794448, phi_roll: -0.039052380946659776, phi_yaw: -0.09457617724416836, phi_add: 0.10439181323428838, dphi_roll: 0.2543454784695712, dphi_yaw: 0.06385436518689795, dphi_add: 0.04907753967250696, bias: 0.18899811511023856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938526943778513, inter_leg: 1.1358697419029804, stance_knee: 1.007564949662018, swing_knee: 1.0316397738730674, stance_ankle: 1.0261836432513658, swing_ankle: 0.9840105665725075, hip_adduction: 0.9811648173922691}
    pd_gains:
      upper_body: {kp: 36.85719512119894, kd: 1.0913476543658664}
      inter_leg: {kp: 28.084300523902584, kd: 0.26104553604243314}
      stance_knee: {kp: 39.598095853186194, kd: 1.2766205972510316}
      swing_knee: {kp: 2.669432602217984, kd: 0.08670379903665744}
      stance_ankle: {kp: 34.392702842933, kd: 0.44647498519261697}
      swing_ankle: {kp: 6.68465285963137, kd: 0.45322953620300055}
      hip_adduction: {kp: 15.606379102975215, kd: 1.0886794990894275}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13011466485353573, phi_a_st: 0.06963435733915857, dphi_b: -0.1157478375464887, dphi_k_st: 0.05931443537916979, dphi_k_sw: 0.10932106076365715, dphi_a_st: -0.09085532701473521, bias: -0.20187667019636932}
      inter_leg: {phi_t_st: 0.1433337094964055, phi_il: 0.06754286925636718, phi_k_st: 0.015407272557424537, phi_k_sw: -0.05664499510027212, phi_a_st: 0.013287746544471127, dphi_il: -0.24472192810404794, bias: 0.7214725351174748}
      stance_knee: {phi_k_st: -0.1379363170983893, dphi_k_st: 0.03052812590316044, bias: 0.13112712971370133}
      swing_knee: {phi_k_sw: 0.08937361266724309, dphi_k_sw: -0.013980777056492937, bias: -0.12432007714841423}
      stance_ankle: {phi_b: -0.029362464378239042, phi_k_st: -0.0801253944523631, phi_a_st: 0.16658976354741514, phi_a_sw: 0.14355495562675316, dphi_t_st: 0.026354658436510508, dphi_il: 0.0857403467876778, dphi_k_st: -0.1932487174058659, dphi_a_st: -0.006723287920641128, dphi_a_sw: 0.0708832335051029, bias: -0.3976356063685106}
      swing_ankle: {phi_a_sw: -0.04492005467434904, dphi_a_sw: 0.027427808378096746, bias: -0.02611231134123857}
      hip_adduction: {phi_a_st: 0.07243922564704497, dphi_a_st: 0.058301838573659184, phi_roll: -0.03502042875596479, phi_yaw: -0.09884669780261192, phi_add: 0.058424085514708964, dphi_roll: 0.29859106363624055, dphi_yaw: 0.06109502621124425, dphi_add: 0.059107718958091374, bias: 0.15353447805366874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9256906674206583, inter_leg: 1.1378915531920963, stance_knee: 0.978466632148446, swing_knee: 1.0518388502185618, stance_ankle: 0.9793591389659475, swing_ankle: 0.9857286013688548, hip_adduction: 1.0119765915359833}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.098760813764183}
      inter_leg: {kp: 28.075030290448346, kd: 0.2611940611441298}
      stance_knee: {kp: 39.614964324633114, kd: 1.2677421926506665}
      swing_knee: {kp: 2.688072984540309, kd: 0.060743510927675354}
      stance_ankle: {kp: 34.39177159504411, kd: 0.44315772097796025}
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
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.05603178487616607, dphi_b: -0.10718729820024392, dphi_k_st: 0.04286924718707261, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.07119343199208955, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.023605293846186568, phi_k_sw: -0.06358278928047216, phi_a_st: 0.030857673440857162, dphi_il: -0.2484064150296961, bias: 0.7219891994279747}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.002261199973334168, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08934383351802494, dphi_k_sw: -0.08342234885447869, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.031096180838755448, phi_k_st: -0.06454791947739952, phi_a_st: 0.16691182256594303, phi_a_sw: 0.13576419125505748, dphi_t_st: 0.029306582001689074, dphi_il: 0.06628842428019906, dphi_k_st: -0.16557685893052002, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.05271397523925367, dphi_a_sw: 0.023432669824138167, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.014670737550546903, phi_yaw: -0.07180293662422144, phi_add: 0.10520195254551573, dphi_roll: 0.28583093241216684, dphi_yaw: 0.050453559891114046, dphi_add: 0.043530080605622724, bias: 0.17032831239685756}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396876674655583, inter_leg: 1.157546745565172, stance_knee: 0.999711869830698, swing_knee: 1.0698638125689615, stance_ankle: 0.9834042288981178, swing_ankle: 0.9776879651030728, hip_adduction: 0.9949804182004681}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.093774005538041}
      inter_leg: {kp: 28.014615698374822, kd: 0.24171022979305665}
      stance_knee: {kp: 39.64543868123469, kd: 1.2747213076533297}
      swing_knee: {kp: 2.671306230590047, kd: 0.07608995986224537}
      stance_ankle: {kp: 34.43017414448465, kd: 0.4251102118998325}
      swing_ankle: {kp: 6.655386268313722, kd: 0.4460576657039028}
      hip_adduction: {kp: 15.567642374262597, kd: 1.1026692668524378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13825617658572967, phi_a_st: 0.0877682717968584, dphi_b: -0.15580662007056484, dphi_k_st: 0.07956561265432117, dphi_k_sw: 0.10275480793725113, dphi_a_st: -0.07542636491231143, bias: -0.24164742431922975}
      inter_leg: {phi_t_st: 0.1509180393643103, phi_il: 0.05399359151683373, phi_k_st: 0.014883379474080565, phi_k_sw: -0.04061684487526865, phi_a_st: 0.03393021994989777, dphi_il: -0.25784921774019304, bias: 0.7295852928956391}
      stance_knee: {phi_k_st: -0.13558402810265147, dphi_k_st: 0.026496834556219172, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.08399586973248842, dphi_k_sw: -0.016961213111797758, bias: -0.08677476470191635}
      stance_ankle: {phi_b: -0.018702475221701348, phi_k_st: -0.06270478680685487, phi_a_st: 0.1591322620474556, phi_a_sw: 0.12350138042116852, dphi_t_st: 0.039173160819920456, dphi_il: 0.05761946129225658, dphi_k_st: -0.16471710267590076, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.038035603838016435, bias: -0.3984353084363736}
      swing_ankle: {phi_a_sw: -0.04364321862512688, dphi_a_sw: 0.04621240866294045, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.06189494030412914, dphi_a_st: 0.039665855145531934, phi_roll: -0.021173188142045787, phi_yaw: -0.08570534104573888, phi_add: 0.09432794009120289, dphi_roll: 0.26284634730568407, dphi_yaw: 0.038700182265437796, dphi_add: 0.06601445585869561, bias: 0.1402293326250492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9284030800581671, inter_leg: 1.131948015483188, stance_knee: 0.9701762971748626, swing_knee: 1.0471668841936643, stance_ankle: 1.0011558634348716, swing_ankle: 0.9743722207393156, hip_adduction: 0.9946309243132702}
    pd_gains:
      upper_body: {kp: 36.86365531109898, kd: 1.0851881821281766}
      inter_leg: {kp: 28.08922238525688, kd: 0.25508789038309293}
      stance_knee: {kp: 39.648223195146066, kd: 1.2561744757597926}
      swing_knee: {kp: 2.6725689221439053, kd: 0.07241554352250956}
      stance_ankle: {kp: 34.44385911605396, kd: 0.47449448924821347}
      swing_ankle: {kp: 6.6845971283606795, kd: 0.44528823154037056}
      hip_adduction: {kp: 15.586250710430173, kd: 1.1043273433599412}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1278750800721147, phi_a_st: 0.08857860307774604, dphi_b: -0.1175546250278993, dphi_k_st: 0.06667902682507484, dphi_k_sw: 0.10207995575082009, dphi_a_st: -0.09346669495635127, bias: -0.22107138924752467}
      inter_leg: {phi_t_st: 0.14774462221303464, phi_il: 0.04967265424445256, phi_k_st: 0.009996510117400492, phi_k_sw: -0.053701067426827676, phi_a_st: 0.01596652186771077, dphi_il: -0.247739686066585, bias: 0.7272088876169317}
      stance_knee: {phi_k_st: -0.10171655301331255, dphi_k_st: 0.04834259758847222, bias: 0.11848672514269626}
      swing_knee: {phi_k_sw: 0.10233299142310083, dphi_k_sw: -0.06362703939320524, bias: -0.08711254646966471}
      stance_ankle: {phi_b: -0.027905694456868316, phi_k_st: -0.04672609440847034, phi_a_st: 0.172421606832676, phi_a_sw: 0.11748547309842702, dphi_t_st: 0.03246591783696216, dphi_il: 0.062090566126922805, dphi_k_st: -0.15332857350757964, dphi_a_st: -0.005298773804721319, dphi_a_sw: 0.05107672571443267, bias: -0.4160830292520072}
      swing_ankle: {phi_a_sw: -0.046490372769964365, dphi_a_sw: 0.0560840728854363, bias: -0.024744988675380997}
      hip_adduction: {phi_a_st: 0.01033296332354968, dphi_a_st: 0.09009521579857091, phi_roll: -0.0234648125504012, phi_yaw: -0.052874825722544906, phi_add: 0.05103030656451184, dphi_roll: 0.2591158997552935, dphi_yaw: 0.06595917385537896, dphi_add: 0.019266031800902646, bias: 0.17044812037692447}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.973599152112779, inter_leg: 1.1225759185633846, stance_knee: 0.9893223600847576, swing_knee: 1.0434104431323845, stance_ankle: 0.9862853864923409, swing_ankle: 0.9799048558169345, hip_adduction: 1.0072960829196256}
    pd_gains:
      upper_body: {kp: 36.826728787916046, kd: 1.0644254581460517}
      inter_leg: {kp: 28.08427948086828, kd: 0.24784727389937605}
      stance_knee: {kp: 39.651402968701156, kd: 1.2638171754130278}
      swing_knee: {kp: 2.6710478682187504, kd: 0.05782988874801244}
      stance_ankle: {kp: 34.44308951837087, kd: 0.4654412743402964}
      swing_ankle: {kp: 6.704942743106379, kd: 0.46268736315964326}
      hip_adduction: {kp: 15.610530243957793, kd: 1.0957753492521132}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14219969303509544, phi_a_st: 0.08838731915434626, dphi_b: -0.13938798721737197, dphi_k_st: 0.07644634567825329, dphi_k_sw: 0.0948133941287088, dphi_a_st: -0.08045473844709893, bias: -0.23013593908303562}
      inter_leg: {phi_t_st: 0.1644437198709488, phi_il: 0.057556172253299905, phi_k_st: 0.02824605772107485, phi_k_sw: -0.06660497541558046, phi_a_st: 0.04376643599224895, dphi_il: -0.25759383901616417, bias: 0.7091974213229617}
      stance_knee: {phi_k_st: -0.13270495762075923, dphi_k_st: 0.028439163442605397, bias: 0.10170297573405428}
      swing_knee: {phi_k_sw: 0.09397202915066728, dphi_k_sw: -0.009566167022712391, bias: -0.1006564758276976}
      stance_ankle: {phi_b: -0.03773417486820028, phi_k_st: -0.04860872079778391, phi_a_st: 0.16270245250602147, phi_a_sw: 0.12446809062071168, dphi_t_st: 0.03599564968452729, dphi_il: 0.0751845652508016, dphi_k_st: -0.15699270908186982, dphi_a_st: -0.0074871678378051025, dphi_a_sw: 0.0592479399621379, bias: -0.4040330587421856}
      swing_ankle: {phi_a_sw: -0.04570797331089306, dphi_a_sw: 0.05318434119480491, bias: -0.008447411420274773}
      hip_adduction: {phi_a_st: 0.0798122836924981, dphi_a_st: 0.0625605511539355, phi_roll: -0.00979982014577381, phi_yaw: -0.07607829019552094, phi_add: 0.09050943252864212, dphi_roll: 0.30191503730347974, dphi_yaw: 0.07340973422829179, dphi_add: 0.03076739812457502, bias: 0.1707317701842006}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9342527376209937, inter_leg: 1.1315867023515993, stance_knee: 1.0054716895081595, swing_knee: 1.0525671034723174, stance_ankle: 0.9716479298971861, swing_ankle: 0.9737074085276703, hip_adduction: 0.9947097894709624}
    pd_gains:
      upper_body: {kp: 36.844833117958714, kd: 1.104880521893754}
      inter_leg: {kp: 28.093303036489026, kd: 0.26900342674707556}
      stance_knee: {kp: 39.60829514428537, kd: 1.2700966621667662}
      swing_knee: {kp: 2.672875054186758, kd: 0.07943336482406822}
      stance_ankle: {kp: 34.3808079933346, kd: 0.43842821368911833}
      swing_ankle: {kp: 6.6805636847028635, kd: 0.41925007429141253}
      hip_adduction: {kp: 15.577564287488832, kd: 1.0664582671757796}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12834849252698013, phi_a_st: 0.05148301696859939, dphi_b: -0.15332438101473042, dphi_k_st: 0.07595849141358167, dphi_k_sw: 0.10329688619267241, dphi_a_st: -0.10024051613814226, bias: -0.23679649105863135}
      inter_leg: {phi_t_st: 0.15449750790581987, phi_il: 0.07977478491990726, phi_k_st: 0.02677565459167837, phi_k_sw: -0.06288647088384666, phi_a_st: 0.0142417397769764, dphi_il: -0.24800724417645537, bias: 0.733615753534509}
      stance_knee: {phi_k_st: -0.12876873028555005, dphi_k_st: 0.027856849388807853, bias: 0.1072117912239807}
      swing_knee: {phi_k_sw: 0.08681926193912301, dphi_k_sw: -0.023824355856829904, bias: -0.09654010391903577}
      stance_ankle: {phi_b: -0.03844440189003852, phi_k_st: -0.06594722283171046, phi_a_st: 0.1952201032255641, phi_a_sw: 0.13501938384794515, dphi_t_st: 0.035632452801689904, dphi_il: 0.06373170879492292, dphi_k_st: -0.15714753533932785, dphi_a_st: -0.01807483615283234, dphi_a_sw: 0.037950226800801706, bias: -0.3938086633253942}
      swing_ankle: {phi_a_sw: -0.049032985713613315, dphi_a_sw: 0.027636227034791967, bias: -0.026365279906778095}
      hip_adduction: {phi_a_st: 0.07923811803495429, dphi_a_st: 0.041464724259799746, phi_roll: -0.012761872326465834, phi_yaw: -0.06645586122958069, phi_add: 0.07313987196214607, dphi_roll: 0.2862508080085347, dphi_yaw: 0.0609154137824225, dphi_add: 0.053256704613283724, bias: 0.17552451296955363}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9389287057413856, inter_leg: 1.116328579617024, stance_knee: 0.9843223852860874, swing_knee: 1.0622360003107245, stance_ankle: 0.9606813821164923, swing_ankle: 0.9897076692672313, hip_adduction: 0.9830518786455575}
    pd_gains:
      upper_body: {kp: 36.858291133540185, kd: 1.1098765691679378}
      inter_leg: {kp: 28.089248149834642, kd: 0.24328232650021936}
      stance_knee: {kp: 39.64658314250447, kd: 1.284369279147606}
      swing_knee: {kp: 2.6800281043223255, kd: 0.0908729709099869}
      stance_ankle: {kp: 34.386314812, kd: 0.4573267892546994}
      swing_ankle: {kp: 6.680643482730796, kd: 0.45322327863171147}
      hip_adduction: {kp: 15.613636908917215, kd: 1.0843109799387323}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14856603725619555, phi_a_st: 0.08889479298125477, dphi_b: -0.1177420598444571, dphi_k_st: 0.06536347329791974, dphi_k_sw: 0.10063338565716705, dphi_a_st: -0.08783941526624611, bias: -0.2126557511320218}
      inter_leg: {phi_t_st: 0.1412400164195516, phi_il: 0.056366057538226474, phi_k_st: 0.013157338345997053, phi_k_sw: -0.04795528575335044, phi_a_st: 0.003155823951546113, dphi_il: -0.2550348173754655, bias: 0.7377923959995597}
      stance_knee: {phi_k_st: -0.1288751190032573, dphi_k_st: 0.030519446349200723, bias: 0.13451276078220034}
      swing_knee: {phi_k_sw: 0.10723599568856144, dphi_k_sw: -0.012101114611350999, bias: -0.07617147535732699}
      stance_ankle: {phi_b: -0.023094889399499892, phi_k_st: -0.05804305051453681, phi_a_st: 0.1697085635193521, phi_a_sw: 0.14545790030796704, dphi_t_st: 0.025055809538317937, dphi_il: 0.056455443612224036, dphi_k_st: -0.18791722398796742, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.05048796662657802, bias: -0.4073462275306417}
      swing_ankle: {phi_a_sw: -0.04418589353323274, dphi_a_sw: 0.05839595632139421, bias: -0.03276269666735213}
      hip_adduction: {phi_a_st: 0.07369917297583829, dphi_a_st: 0.12223256812915029, phi_roll: -0.0305330982384084, phi_yaw: -0.09305329122097425, phi_add: 0.11371423284325, dphi_roll: 0.28106572977502986, dphi_yaw: 0.07129480004161744, dphi_add: 0.06413812175962938, bias: 0.19310095113251485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9260760008384205, inter_leg: 1.129389548853508, stance_knee: 0.997602198352162, swing_knee: 1.0446145120599997, stance_ankle: 0.9885135622909277, swing_ankle: 0.9859707195455023, hip_adduction: 1.009404227359857}
    pd_gains:
      upper_body: {kp: 36.86525197058684, kd: 1.1042764713417073}
      inter_leg: {kp: 28.08426456028854, kd: 0.23428424574433326}
      stance_knee: {kp: 39.58219830484187, kd: 1.274413796437408}
      swing_knee: {kp: 2.677793942882419, kd: 0.062317215208939805}
      stance_ankle: {kp: 34.428228217931675, kd: 0.45122547744145175}
      swing_ankle: {kp: 6.7038060986034775, kd: 0.44942130692658877}
      hip_adduction: {kp: 15.56881472533181, kd: 1.08605720434215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13399312095565225, phi_a_st: 0.060099432349001364, dphi_b: -0.10944452910821023, dphi_k_st: 0.05651522348094866, dphi_k_sw: 0.10018314348164713, dphi_a_st: -0.0678050289917588, bias: -0.23965343944788475}
      inter_leg: {phi_t_st: 0.13552867901031887, phi_il: 0.05878144232488179, phi_k_st: 0.0016513470476588465, phi_k_sw: -0.06839873459836669, phi_a_st: 0.018750325230371016, dphi_il: -0.2560218504452304, bias: 0.727535279892189}
      stance_knee: {phi_k_st: -0.13085563540920714, dphi_k_st: 0.06193524486210657, bias: 0.13800120491628762}
      swing_knee: {phi_k_sw: 0.09092931785440793, dphi_k_sw: -0.021116714930513137, bias: -0.08608154225111264}
      stance_ankle: {phi_b: -0.02435543300454395, phi_k_st: -0.07064327051620577, phi_a_st: 0.16606650987793653, phi_a_sw: 0.12720010374000096, dphi_t_st: 0.05585407299945116, dphi_il: 0.06419510145163554, dphi_k_st: -0.15351521464088386, dphi_a_st: -0.004460660288045324, dphi_a_sw: 0.04318590458338156, bias: -0.403051138189492}
      swing_ankle: {phi_a_sw: -0.10051137895572029, dphi_a_sw: 0.04642911769397929, bias: -0.013142790852748972}
      hip_adduction: {phi_a_st: 0.06879547316888708, dphi_a_st: 0.049621632220563525, phi_roll: -0.016344781858377445, phi_yaw: -0.09083231200052358, phi_add: 0.09848283246991849, dphi_roll: 0.28327694245278395, dphi_yaw: 0.0705268071204225, dphi_add: 0.06572915577318386, bias: 0.14273582501808268}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630863290434373, inter_leg: 1.132396813905919, stance_knee: 1.0111544019564318, swing_knee: 1.0619464095987619, stance_ankle: 0.9991724934286912, swing_ankle: 0.9841581394691744, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.84866645002759, kd: 1.0807842848082412}
      inter_leg: {kp: 28.068519528161136, kd: 0.26328550370842124}
      stance_knee: {kp: 39.65280930245705, kd: 1.268042214549933}
      swing_knee: {kp: 2.6823967200415884, kd: 0.07096442810456441}
      stance_ankle: {kp: 34.384440563958016, kd: 0.46644011635261856}
      swing_ankle: {kp: 6.705147024606896, kd: 0.42920504568627005}
      hip_adduction: {kp: 15.585880990538971, kd: 1.06601264056216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14499713145860155, phi_a_st: 0.08308391084086819, dphi_b: -0.13973934808195745, dphi_k_st: 0.08073509998694045, dphi_k_sw: 0.08533240390734316, dphi_a_st: -0.06704485772589958, bias: -0.21558430262825973}
      inter_leg: {phi_t_st: 0.1797372126948297, phi_il: 0.08633459747310256, phi_k_st: 0.022116217876856373, phi_k_sw: -0.06287223754783257, phi_a_st: -0.011500990444189067, dphi_il: -0.24725994044712313, bias: 0.7287944403720855}
      stance_knee: {phi_k_st: -0.13714771379502091, dphi_k_st: 0.036822024343038884, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.08707276147326533, dphi_k_sw: -0.04861306694974949, bias: -0.1043855316024997}
      stance_ankle: {phi_b: -0.03382317586082057, phi_k_st: -0.05106935087564013, phi_a_st: 0.176538292186404, phi_a_sw: 0.12894319815958688, dphi_t_st: 0.0399187653098626, dphi_il: 0.05757787139110973, dphi_k_st: -0.13468015931283558, dphi_a_st: -0.019455547935461046, dphi_a_sw: 0.036080145000751476, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.10437477266759287, dphi_a_sw: 0.0656590333654169, bias: -0.01328910706177721}
      hip_adduction: {phi_a_st: 0.06278886377643411, dphi_a_st: 0.03779869611573592, phi_roll: -0.021759419251694764, phi_yaw: -0.05363250562992713, phi_add: 0.10491141584888525, dphi_roll: 0.25179683682595505, dphi_yaw: 0.06467425057559967, dphi_add: 0.05372005290737442, bias: 0.17874158724622163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9321121329790476, inter_leg: 1.1225758985932017, stance_knee: 1.0107351784064373, swing_knee: 1.0470217998657723, stance_ankle: 0.9947621577357884, swing_ankle: 0.9723920930108285, hip_adduction: 1.0080085114417243}
    pd_gains:
      upper_body: {kp: 36.828003986358006, kd: 1.0704915766008951}
      inter_leg: {kp: 28.077280841401368, kd: 0.26816561154574237}
      stance_knee: {kp: 39.621640845462565, kd: 1.2683179844659505}
      swing_knee: {kp: 2.6965910484939055, kd: 0.0808955178115918}
      stance_ankle: {kp: 34.42141413550333, kd: 0.44659655438412293}
      swing_ankle: {kp: 6.676592970221556, kd: 0.4397625264176803}
      hip_adduction: {kp: 15.560797317389904, kd: 1.1152095428087823}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1427319830516134, phi_a_st: 0.09511512246378374, dphi_b: -0.14743816707820093, dphi_k_st: 0.06154437830975007, dphi_k_sw: 0.09626259020748876, dphi_a_st: -0.07361819869934566, bias: -0.22524342601297687}
      inter_leg: {phi_t_st: 0.14106407568991502, phi_il: 0.06592014042602898, phi_k_st: 0.015147417663328295, phi_k_sw: -0.06778398110150788, phi_a_st: 0.007326422236211942, dphi_il: -0.24946870566331852, bias: 0.7334920297595666}
      stance_knee: {phi_k_st: -0.12991240930864958, dphi_k_st: 0.0032965866891972503, bias: 0.1165441158460227}
      swing_knee: {phi_k_sw: 0.08159363900192236, dphi_k_sw: -0.05957811280675422, bias: -0.1228176041794122}
      stance_ankle: {phi_b: -0.029991375605692552, phi_k_st: -0.05496637711788278, phi_a_st: 0.14946914065554556, phi_a_sw: 0.1306693917569512, dphi_t_st: 0.054144680635636246, dphi_il: 0.0704445097566832, dphi_k_st: -0.14861751979708182, dphi_a_st: -0.023196059592634096, dphi_a_sw: 0.056605417845475556, bias: -0.41526762625359603}
      swing_ankle: {phi_a_sw: -0.051232639187643036, dphi_a_sw: 0.031423111042420175, bias: -0.017731365974318566}
      hip_adduction: {phi_a_st: 0.06918700949006626, dphi_a_st: 0.03720229909999336, phi_roll: -0.04653253711714968, phi_yaw: -0.0867673656900329, phi_add: 0.12350612133009614, dphi_roll: 0.2997691469488187, dphi_yaw: 0.056087743963013394, dphi_add: 0.05673915483009949, bias: 0.18105025324437263}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380508259392735, inter_leg: 1.1401536395969465, stance_knee: 1.0098553720014491, swing_knee: 1.0513005898888856, stance_ankle: 1.0042746179071267, swing_ankle: 0.9773809121412516, hip_adduction: 1.0714537273061415}
    pd_gains:
      upper_body: {kp: 36.863905761386434, kd: 1.0895072965817552}
      inter_leg: {kp: 28.015122443123257, kd: 0.24636147313680162}
      stance_knee: {kp: 39.59454297691987, kd: 1.2636542156489505}
      swing_knee: {kp: 2.677979381392614, kd: 0.06410191635222519}
      stance_ankle: {kp: 34.43038384032623, kd: 0.46111641283450855}
      swing_ankle: {kp: 6.653125309405252, kd: 0.4548009355444815}
      hip_adduction: {kp: 15.625256592064757, kd: 1.0992042075188042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1313248690614896, phi_a_st: 0.06962749133620647, dphi_b: -0.11602224211881466, dphi_k_st: 0.06397045419906555, dphi_k_sw: 0.09997463425973839, dphi_a_st: -0.0691487879920631, bias: -0.21998775008445762}
      inter_leg: {phi_t_st: 0.14504945083312412, phi_il: 0.03958426243688384, phi_k_st: 0.000919785351251666, phi_k_sw: -0.05798491910886656, phi_a_st: 0.012798472614948602, dphi_il: -0.24573254215657062, bias: 0.7070825914718424}
      stance_knee: {phi_k_st: -0.126734944837119, dphi_k_st: 0.07119888881470965, bias: 0.12507153742467766}
      swing_knee: {phi_k_sw: 0.08665578591286117, dphi_k_sw: -0.06449826957380732, bias: -0.08571107108964893}
      stance_ankle: {phi_b: -0.022117373286120866, phi_k_st: -0.05109335844207614, phi_a_st: 0.16410865461121876, phi_a_sw: 0.13060235381186824, dphi_t_st: 0.030587399771707588, dphi_il: 0.056879102650368586, dphi_k_st: -0.15369124234335857, dphi_a_st: 0.020929755892857293, dphi_a_sw: 0.043767241168493155, bias: -0.40138155556725524}
      swing_ankle: {phi_a_sw: -0.09859124016436907, dphi_a_sw: 0.05651636873409443, bias: -0.02465981928193287}
      hip_adduction: {phi_a_st: 0.07225728628121128, dphi_a_st: 0.04692771524983211, phi_roll: -0.006937833114124008, phi_yaw: -0.07628319821556094, phi_add: 0.054821224433899404, dphi_roll: 0.3023907649218065, dphi_yaw: 0.07218148601317743, dphi_add: 0.06144288833716002, bias: 0.1445684502504929}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9452045545756733, inter_leg: 1.1333117661005114, stance_knee: 1.006077794006196, swing_knee: 1.0512079147540714, stance_ankle: 0.9747337115497232, swing_ankle: 0.9710922225574876, hip_adduction: 1.0107837732094438}
    pd_gains:
      upper_body: {kp: 36.84394709159721, kd: 1.0775180731069594}
      inter_leg: {kp: 28.02687016539897, kd: 0.2636133700733468}
      stance_knee: {kp: 39.65111008993499, kd: 1.2897876577563814}
      swing_knee: {kp: 2.696520671942447, kd: 0.08054641970687769}
      stance_ankle: {kp: 34.427278177700025, kd: 0.41368875963121027}
      swing_ankle: {kp: 6.6984460971221065, kd: 0.4499642027058596}
      hip_adduction: {kp: 15.616223977116437, kd: 1.0665688387900927}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12655496967502644, phi_a_st: 0.07823987999996415, dphi_b: -0.11059290749051127, dphi_k_st: 0.08316946209685883, dphi_k_sw: 0.10729494686169479, dphi_a_st: -0.04862391260304954, bias: -0.251098062739777}
      inter_leg: {phi_t_st: 0.15187633065805364, phi_il: 0.08426447998738774, phi_k_st: 0.041228029059254045, phi_k_sw: -0.07140778982869533, phi_a_st: 0.016542505549704063, dphi_il: -0.2446130877160896, bias: 0.7320807129491941}
      stance_knee: {phi_k_st: -0.13102372863304534, dphi_k_st: 0.030812269420267786, bias: 0.13409228256758193}
      swing_knee: {phi_k_sw: 0.1037869165996055, dphi_k_sw: -0.05447983292565839, bias: -0.1322110232121366}
      stance_ankle: {phi_b: -0.016287897614807617, phi_k_st: -0.053330713358000784, phi_a_st: 0.17977411554379125, phi_a_sw: 0.12886001029950633, dphi_t_st: 0.03799122389469351, dphi_il: 0.06344525706592025, dphi_k_st: -0.13838669442662635, dphi_a_st: 0.01431465079062074, dphi_a_sw: 0.04394975533826391, bias: -0.4003263737368646}
      swing_ankle: {phi_a_sw: -0.11540438574626642, dphi_a_sw: 0.050903205869201266, bias: -0.0150506999482119}
      hip_adduction: {phi_a_st: 0.07246084517801428, dphi_a_st: 0.06479714470615995, phi_roll: -0.0020566425615813552, phi_yaw: -0.0709216756342551, phi_add: 0.0613981715532053, dphi_roll: 0.25533586357588806, dphi_yaw: 0.06873918586369135, dphi_add: 0.05348533345451344, bias: 0.1612460730282634}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9251001059880832, inter_leg: 1.1002000215404566, stance_knee: 0.9951188679770178, swing_knee: 1.05936547484478, stance_ankle: 0.9693542603241915, swing_ankle: 0.9778870120285804, hip_adduction: 1.0302026911717812}
    pd_gains:
      upper_body: {kp: 36.84191022080456, kd: 1.066024387673331}
      inter_leg: {kp: 28.073828411116175, kd: 0.26372910879872996}
      stance_knee: {kp: 39.63964136833943, kd: 1.2926527398991086}
      swing_knee: {kp: 2.691421090528332, kd: 0.0712575467619032}
      stance_ankle: {kp: 34.39193201748796, kd: 0.4574031451967653}
      swing_ankle: {kp: 6.6867323272431385, kd: 0.45296554167518616}
      hip_adduction: {kp: 15.54913020298583, kd: 1.0957253608843625}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1426632057828729, phi_a_st: 0.09080766270435717, dphi_b: -0.12817481814644782, dphi_k_st: 0.06450469924316729, dphi_k_sw: 0.1089466561925853, dphi_a_st: -0.08958425114972146, bias: -0.2323650416463911}
      inter_leg: {phi_t_st: 0.14411669819334894, phi_il: 0.07522944194767418, phi_k_st: 0.016236900836463033, phi_k_sw: -0.07175216272610545, phi_a_st: 0.013891313389094821, dphi_il: -0.24926240822260434, bias: 0.7312766633512233}
      stance_knee: {phi_k_st: -0.14041163488997832, dphi_k_st: 0.012181235545567716, bias: 0.12155631679945025}
      swing_knee: {phi_k_sw: 0.08522285148584473, dphi_k_sw: -0.005000840775262075, bias: -0.07724391786764868}
      stance_ankle: {phi_b: 0.003031260039209404, phi_k_st: -0.05803291845933394, phi_a_st: 0.14337392095017776, phi_a_sw: 0.12388977768365084, dphi_t_st: 0.037509126814390635, dphi_il: 0.07739945869151832, dphi_k_st: -0.16505479159132466, dphi_a_st: 0.000878096189248642, dphi_a_sw: 0.06126427640773834, bias: -0.4005412040143462}
      swing_ankle: {phi_a_sw: -0.059479434982731345, dphi_a_sw: -0.0011541371142425438, bias: -0.02916503951923836}
      hip_adduction: {phi_a_st: 0.08291424766078306, dphi_a_st: 0.08093966541590401, phi_roll: -0.005056214766778451, phi_yaw: -0.09884019167225569, phi_add: 0.05507380747752372, dphi_roll: 0.3240988799001461, dphi_yaw: 0.06883551425162833, dphi_add: 0.0563761181830464, bias: 0.16179897348128416}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9643585722839384, inter_leg: 1.1234548170275098, stance_knee: 0.9908069436289365, swing_knee: 1.0485218653829709, stance_ankle: 0.9613496390854412, swing_ankle: 0.9825907964543245, hip_adduction: 1.0107642055689814}
    pd_gains:
      upper_body: {kp: 36.86157993855264, kd: 1.0704006532148058}
      inter_leg: {kp: 28.08834857971031, kd: 0.2651058571772589}
      stance_knee: {kp: 39.64691920828916, kd: 1.2710800967866553}
      swing_knee: {kp: 2.692306969732076, kd: 0.06883273866901055}
      stance_ankle: {kp: 34.38797251129877, kd: 0.40718654558057793}
      swing_ankle: {kp: 6.710524645023377, kd: 0.456980399107505}
      hip_adduction: {kp: 15.586214011826764, kd: 1.1088114759518717}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1284882985219949, phi_a_st: 0.09694118907949198, dphi_b: -0.1393209708192052, dphi_k_st: 0.0904102588333267, dphi_k_sw: 0.10216417302664939, dphi_a_st: -0.04799589743274484, bias: -0.2385327778635543}
      inter_leg: {phi_t_st: 0.13144252708239193, phi_il: 0.0782913727372708, phi_k_st: 0.02326493425244973, phi_k_sw: -0.06161517340345797, phi_a_st: 0.011590640040904428, dphi_il: -0.2734442466704116, bias: 0.7118460513370892}
      stance_knee: {phi_k_st: -0.13648368631397942, dphi_k_st: 0.025720518461580195, bias: 0.09785691160344691}
      swing_knee: {phi_k_sw: 0.08827342088223133, dphi_k_sw: -0.03702573468442613, bias: -0.10104850256946372}
      stance_ankle: {phi_b: -0.03934968320098531, phi_k_st: -0.045835862034670494, phi_a_st: 0.1886824095026441, phi_a_sw: 0.12446788433261803, dphi_t_st: 0.056231450589108785, dphi_il: 0.05817220387376443, dphi_k_st: -0.18607610130882013, dphi_a_st: -0.007075988038131993, dphi_a_sw: 0.06645057604674996, bias: -0.4135692689353524}
      swing_ankle: {phi_a_sw: -0.0957749121662428, dphi_a_sw: 0.036772309720269555, bias: -0.016228942175453002}
      hip_adduction: {phi_a_st: 0.0744525301496265, dphi_a_st: 0.04834910458910602, phi_roll: -0.010868980015901572, phi_yaw: -0.08575997292741094, phi_add: 0.09777360651725625, dphi_roll: 0.3024377167329362, dphi_yaw: 0.03816804192807318, dphi_add: 0.0468441746699695, bias: 0.16116652834592482}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9421085620200417, inter_leg: 1.1474089597948973, stance_knee: 0.9890042634759142, swing_knee: 1.0425909577080001, stance_ankle: 0.977949462693825, swing_ankle: 0.9736867968113864, hip_adduction: 1.0060937396388179}
    pd_gains:
      upper_body: {kp: 36.83465340865217, kd: 1.0975085502557145}
      inter_leg: {kp: 28.080298202433287, kd: 0.2424327466519592}
      stance_knee: {kp: 39.63289495409695, kd: 1.2893281339516003}
      swing_knee: {kp: 2.687468043914012, kd: 0.05982341478366799}
      stance_ankle: {kp: 34.42351907617701, kd: 0.43478550633199886}
      swing_ankle: {kp: 6.682963808927149, kd: 0.4307642122415048}
      hip_adduction: {kp: 15.592762687214647, kd: 1.1059728428647775}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13538748922176036, phi_a_st: 0.06970032969080603, dphi_b: -0.11329594590743, dphi_k_st: 0.059331041966496294, dphi_k_sw: 0.10093246260359784, dphi_a_st: -0.0768436937183785, bias: -0.2080504660531846}
      inter_leg: {phi_t_st: 0.1490077591125027, phi_il: 0.06709478252791254, phi_k_st: 0.03416938211094848, phi_k_sw: -0.07243921054597692, phi_a_st: -0.004699829304300003, dphi_il: -0.23902572662887708, bias: 0.7222152555575881}
      stance_knee: {phi_k_st: -0.11904852809583669, dphi_k_st: 0.0008994257914784478, bias: 0.11936294315550428}
      swing_knee: {phi_k_sw: 0.0921318275438837, dphi_k_sw: -0.07074501897795023, bias: -0.0891502242846423}
      stance_ankle: {phi_b: -0.028153537578562045, phi_k_st: -0.057696905729465224, phi_a_st: 0.17227469620411112, phi_a_sw: 0.11811472183753714, dphi_t_st: 0.027455935071466025, dphi_il: 0.06217758821603523, dphi_k_st: -0.1827555972796926, dphi_a_st: 0.0007093825324540799, dphi_a_sw: 0.03779117743842384, bias: -0.41768889082103283}
      swing_ankle: {phi_a_sw: -0.05270832148406469, dphi_a_sw: 0.05255984102496485, bias: -0.016907050401574773}
      hip_adduction: {phi_a_st: 0.06400944094933399, dphi_a_st: 0.11966371559360402, phi_roll: -0.03076853123726297, phi_yaw: -0.10687431481632145, phi_add: 0.10142324255764056, dphi_roll: 0.29630404102814367, dphi_yaw: 0.06302612109880218, dphi_add: 0.021987543326918383, bias: 0.1670535582566636}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9337388378260515, inter_leg: 1.1415707780929918, stance_knee: 0.9733155297602568, swing_knee: 1.0390810052815933, stance_ankle: 0.985245622157978, swing_ankle: 0.9893235313944905, hip_adduction: 0.9935625518113963}
    pd_gains:
      upper_body: {kp: 36.86888694252987, kd: 1.0786584507447277}
      inter_leg: {kp: 28.075879889218015, kd: 0.24327490341764138}
      stance_knee: {kp: 39.63545005566709, kd: 1.2758741041809527}
      swing_knee: {kp: 2.6812901027062543, kd: 0.0659367092758275}
      stance_ankle: {kp: 34.42967634937433, kd: 0.45458477074815873}
      swing_ankle: {kp: 6.679185229208147, kd: 0.4514879217428795}
      hip_adduction: {kp: 15.57948266607842, kd: 1.0741546397641002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1214294574856287, phi_a_st: 0.08898815922570742, dphi_b: -0.11946950184212432, dphi_k_st: 0.08302827969061816, dphi_k_sw: 0.10848578540378401, dphi_a_st: -0.09614739909968145, bias: -0.21526742861277567}
      inter_leg: {phi_t_st: 0.15047119932605343, phi_il: 0.05621702439122424, phi_k_st: 0.025088271755433857, phi_k_sw: -0.06389154910231366, phi_a_st: 0.0027052952932650077, dphi_il: -0.2544370326172124, bias: 0.7298171219457048}
      stance_knee: {phi_k_st: -0.11249616889256416, dphi_k_st: 0.021658369190662323, bias: 0.10183412899900096}
      swing_knee: {phi_k_sw: 0.09792467034888014, dphi_k_sw: -0.05563731145472947, bias: -0.1380254357061833}
      stance_ankle: {phi_b: -0.02149085982714709, phi_k_st: -0.04003179289369033, phi_a_st: 0.1639247276600931, phi_a_sw: 0.10245804671627264, dphi_t_st: 0.0389876319217808, dphi_il: 0.08128224095424628, dphi_k_st: -0.18467020210732885, dphi_a_st: -0.005810155398710824, dphi_a_sw: 0.04534663075809697, bias: -0.41245025712387695}
      swing_ankle: {phi_a_sw: -0.04895494526719616, dphi_a_sw: 0.04682259674237608, bias: -0.02744971690971863}
      hip_adduction: {phi_a_st: 0.07380500182579523, dphi_a_st: 0.09080209596219783, phi_roll: -0.023401659514680782, phi_yaw: -0.08881694661392502, phi_add: 0.04915106900945686, dphi_roll: 0.25773789711979955, dphi_yaw: 0.07758655831904619, dphi_add: 0.0654068327158016, bias: 0.16803567442116163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9565400241701459, inter_leg: 1.1390472407599896, stance_knee: 0.9820646747735007, swing_knee: 1.0726540659894772, stance_ankle: 0.9804584172452453, swing_ankle: 0.9741802088457332, hip_adduction: 0.997747950797794}
    pd_gains:
      upper_body: {kp: 36.86058913803763, kd: 1.0974263379944753}
      inter_leg: {kp: 28.08595141430641, kd: 0.2380647461235175}
      stance_knee: {kp: 39.588478024539384, kd: 1.273587788646429}
      swing_knee: {kp: 2.717730608797594, kd: 0.08317221589871696}
      stance_ankle: {kp: 34.43608815457262, kd: 0.43150153696322247}
      swing_ankle: {kp: 6.70142782514534, kd: 0.44510257979168005}
      hip_adduction: {kp: 15.583512997650109, kd: 1.0548408896292172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1533397026227375, phi_a_st: 0.07605617601890291, dphi_b: -0.12527338033569568, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.10882760859119632, dphi_a_st: -0.07259492403583322, bias: -0.21546743722335523}
      inter_leg: {phi_t_st: 0.14137299062537179, phi_il: 0.08298842581521203, phi_k_st: 0.01777725372522592, phi_k_sw: -0.06594045295930957, phi_a_st: 0.0043663714257278635, dphi_il: -0.26136736111297637, bias: 0.7238339211883725}
      stance_knee: {phi_k_st: -0.11167797393038635, dphi_k_st: 0.02155657975423344, bias: 0.12222670013676191}
      swing_knee: {phi_k_sw: 0.09560946821733808, dphi_k_sw: -0.06224476816322656, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.01952664884777423, phi_k_st: -0.059991237197942325, phi_a_st: 0.15040142997037922, phi_a_sw: 0.14590184854311908, dphi_t_st: 0.02375634193259612, dphi_il: 0.07077483886176182, dphi_k_st: -0.18192118664080859, dphi_a_st: -0.016525949200293124, dphi_a_sw: 0.032483703932141526, bias: -0.40581764372691315}
      swing_ankle: {phi_a_sw: -0.043836382609297564, dphi_a_sw: 0.023949156760970786, bias: -0.02580414757786151}
      hip_adduction: {phi_a_st: 0.06843279773382585, dphi_a_st: 0.04083071823899307, phi_roll: -0.025991671277551417, phi_yaw: -0.08431320521136652, phi_add: 0.049352025902512996, dphi_roll: 0.27450883978726065, dphi_yaw: 0.049764677326721816, dphi_add: 0.04582461645180106, bias: 0.18706433322781219}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9085917805472166, inter_leg: 1.1424635108428602, stance_knee: 0.9876244331011134, swing_knee: 1.0552964341972315, stance_ankle: 1.0162721093419893, swing_ankle: 0.9722258351645615, hip_adduction: 1.0161847893220093}
    pd_gains:
      upper_body: {kp: 36.847058385760825, kd: 1.1087460816578663}
      inter_leg: {kp: 28.0178870119529, kd: 0.23510263818403146}
      stance_knee: {kp: 39.641642922516034, kd: 1.264435923280859}
      swing_knee: {kp: 2.680459615335028, kd: 0.07363365826550976}
      stance_ankle: {kp: 34.474758682851814, kd: 0.4531172793640512}
      swing_ankle: {kp: 6.654492527879723, kd: 0.4446420541420537}
      hip_adduction: {kp: 15.619563627193081, kd: 1.1020718533204856}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12426316561507814, phi_a_st: 0.057383054290856494, dphi_b: -0.11626075077376474, dphi_k_st: 0.05716466876394336, dphi_k_sw: 0.10107936897341696, dphi_a_st: -0.09565922307310393, bias: -0.24895092366000163}
      inter_leg: {phi_t_st: 0.1546944217402951, phi_il: 0.05944592046398378, phi_k_st: 0.023298444520730245, phi_k_sw: -0.04701169361568391, phi_a_st: 0.03080658534599285, dphi_il: -0.25218346084530563, bias: 0.7170028143412739}
      stance_knee: {phi_k_st: -0.13700670033807935, dphi_k_st: 0.024952955189504175, bias: 0.13752074543924134}
      swing_knee: {phi_k_sw: 0.09619086496742803, dphi_k_sw: -0.018407167194317536, bias: -0.0811513729120111}
      stance_ankle: {phi_b: -0.008060184193670671, phi_k_st: -0.051244005791254064, phi_a_st: 0.17026802417408107, phi_a_sw: 0.1278266032203723, dphi_t_st: 0.024294687315595906, dphi_il: 0.080176270008048, dphi_k_st: -0.1659808493292098, dphi_a_st: 0.019583383360827968, dphi_a_sw: 0.045150407278929106, bias: -0.39851471717646003}
      swing_ankle: {phi_a_sw: -0.04763168866792415, dphi_a_sw: 0.023307872245330125, bias: -0.019218345373662772}
      hip_adduction: {phi_a_st: 0.07798537532148032, dphi_a_st: 0.05316359199802613, phi_roll: -0.007967935252116465, phi_yaw: -0.06590417341815459, phi_add: 0.03872320057140742, dphi_roll: 0.2978467489279582, dphi_yaw: 0.05774237199277607, dphi_add: 0.06149522208192451, bias: 0.14437589438396828}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9630863290434373, inter_leg: 1.132396813905919, stance_knee: 0.9985679287003982, swing_knee: 1.0726540659894772, stance_ankle: 0.9672069849412159, swing_ankle: 0.9741802088457332, hip_adduction: 1.0092373321907997}
    pd_gains:
      upper_body: {kp: 36.843343530629106, kd: 1.0974263379944753}
      inter_leg: {kp: 28.095209348581665, kd: 0.30003240986378676}
      stance_knee: {kp: 39.65297107612557, kd: 1.266041459995782}
      swing_knee: {kp: 2.700189553141295, kd: 0.07946892465437363}
      stance_ankle: {kp: 34.384440563958016, kd: 0.43150153696322247}
      swing_ankle: {kp: 6.705147024606896, kd: 0.4130111277829141}
      hip_adduction: {kp: 15.572838963499423, kd: 1.0548408896292172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14499713145860155, phi_a_st: 0.08308391084086819, dphi_b: -0.1549663579353683, dphi_k_st: 0.08314343329371357, dphi_k_sw: 0.08066132056225901, dphi_a_st: -0.07259492403583322, bias: -0.24239062626621583}
      inter_leg: {phi_t_st: 0.14137299062537179, phi_il: 0.07738254432432859, phi_k_st: 0.01777725372522592, phi_k_sw: -0.06594045295930957, phi_a_st: 0.031596062968955445, dphi_il: -0.24725994044712313, bias: 0.7287944403720855}
      stance_knee: {phi_k_st: -0.13714771379502091, dphi_k_st: 0.028253596671166024, bias: 0.08259261904689523}
      swing_knee: {phi_k_sw: 0.09560946821733808, dphi_k_sw: -0.055482134927125754, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.02942446760004637, phi_k_st: -0.059991237197942325, phi_a_st: 0.19133056175632532, phi_a_sw: 0.14590184854311908, dphi_t_st: 0.0399187653098626, dphi_il: 0.05757787139110973, dphi_k_st: -0.1601301459819929, dphi_a_st: -0.016525949200293124, dphi_a_sw: 0.032483703932141526, bias: -0.4144630593841677}
      swing_ankle: {phi_a_sw: -0.043836382609297564, dphi_a_sw: 0.03840318867369316, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.06053229879374648, dphi_a_st: 0.04083071823899307, phi_roll: -0.021759419251694764, phi_yaw: -0.08431320521136652, phi_add: 0.09697092897552365, dphi_roll: 0.2633436926500421, dphi_yaw: 0.049764677326721816, dphi_add: 0.05372005290737442, bias: 0.17874158724622163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302138136040554, inter_leg: 1.1553321645114556, stance_knee: 0.9985679287003982, swing_knee: 1.0195497547568397, stance_ankle: 0.993223741085394, swing_ankle: 0.9873992356552064, hip_adduction: 0.9899831303120675}
    pd_gains:
      upper_body: {kp: 36.86058913803763, kd: 1.0974263379944753}
      inter_leg: {kp: 28.08756047922617, kd: 0.2380647461235175}
      stance_knee: {kp: 39.588478024539384, kd: 1.273587788646429}
      swing_knee: {kp: 2.717730608797594, kd: 0.05654727245548276}
      stance_ankle: {kp: 34.43984485822308, kd: 0.43150153696322247}
      swing_ankle: {kp: 6.70142782514534, kd: 0.4130111277829141}
      hip_adduction: {kp: 15.564430514019987, kd: 1.0783494321215013}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12900905216554956, phi_a_st: 0.0930155567478926, dphi_b: -0.12527338033569568, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.10882760859119632, dphi_a_st: -0.09160048985834904, bias: -0.24239062626621583}
      inter_leg: {phi_t_st: 0.14810593317623874, phi_il: 0.08595891301421883, phi_k_st: 0.023735247254923708, phi_k_sw: -0.06862534784501144, phi_a_st: 0.0043663714257278635, dphi_il: -0.26136736111297637, bias: 0.7327924258196543}
      stance_knee: {phi_k_st: -0.12400529368226086, dphi_k_st: 0.028253596671166024, bias: 0.12222670013676191}
      swing_knee: {phi_k_sw: 0.09560946821733808, dphi_k_sw: -0.055482134927125754, bias: -0.13635451074548768}
      stance_ankle: {phi_b: -0.02942446760004637, phi_k_st: -0.059991237197942325, phi_a_st: 0.15040142997037922, phi_a_sw: 0.14590184854311908, dphi_t_st: 0.02375634193259612, dphi_il: 0.07077483886176182, dphi_k_st: -0.1601301459819929, dphi_a_st: -0.016525949200293124, dphi_a_sw: 0.032483703932141526, bias: -0.39813944246040656}
      swing_ankle: {phi_a_sw: -0.043836382609297564, dphi_a_sw: 0.05653452338371641, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.06053229879374648, dphi_a_st: 0.04083071823899307, phi_roll: -0.025991671277551417, phi_yaw: -0.08998406565776206, phi_add: 0.09697092897552365, dphi_roll: 0.2633436926500421, dphi_yaw: 0.07355272200911159, dphi_add: 0.04582461645180106, bias: 0.18706433322781219}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9032650543796908, inter_leg: 1.1498011709788625, stance_knee: 1.0307965114774529, swing_knee: 1.0529566761883433, stance_ankle: 0.9824612333379064, swing_ankle: 0.988696785258335, hip_adduction: 1.0351110940586932}
    pd_gains:
      upper_body: {kp: 36.8566664831075, kd: 1.0956923471372209}
      inter_leg: {kp: 28.05514207015163, kd: 0.2654203169760326}
      stance_knee: {kp: 39.60895977163108, kd: 1.2836648238431914}
      swing_knee: {kp: 2.686331391833196, kd: 0.08832716736208046}
      stance_ankle: {kp: 34.44226306646013, kd: 0.4331016418490109}
      swing_ankle: {kp: 6.696416439018671, kd: 0.42778033251232217}
      hip_adduction: {kp: 15.56037079041532, kd: 1.0594147040304014}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13662693404558585, phi_a_st: 0.08570825669430851, dphi_b: -0.1301826085491518, dphi_k_st: 0.07687118171891023, dphi_k_sw: 0.0795253061313658, dphi_a_st: -0.06720289515766974, bias: -0.2400991298471774}
      inter_leg: {phi_t_st: 0.13784589059263525, phi_il: 0.05361850870307959, phi_k_st: 0.009199165924736267, phi_k_sw: -0.05004163250339402, phi_a_st: 0.007412630819720669, dphi_il: -0.23525517421382777, bias: 0.7265189453826671}
      stance_knee: {phi_k_st: -0.11372815158464866, dphi_k_st: 0.03160580943918301, bias: 0.11073292344178623}
      swing_knee: {phi_k_sw: 0.10068392671100167, dphi_k_sw: -0.07580617650240992, bias: -0.12660158249568365}
      stance_ankle: {phi_b: -0.011914689504213207, phi_k_st: -0.04885875419694603, phi_a_st: 0.17498572885439692, phi_a_sw: 0.1467324314817584, dphi_t_st: 0.03835391702381164, dphi_il: 0.06089286067350168, dphi_k_st: -0.1584065143179933, dphi_a_st: -0.012677968953469062, dphi_a_sw: 0.041257500442115125, bias: -0.41327374719505744}
      swing_ankle: {phi_a_sw: -0.06041114391680409, dphi_a_sw: 0.012906971074422893, bias: -0.02195542181693366}
      hip_adduction: {phi_a_st: 0.05241565381630653, dphi_a_st: 0.04124498165510266, phi_roll: -0.03754444179170406, phi_yaw: -0.08761193206711836, phi_add: 0.09243854720360652, dphi_roll: 0.2724121345518883, dphi_yaw: 0.05412715566762599, dphi_add: 0.04150591274149868, bias: 0.15613819441573704}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9394050514584161, inter_leg: 1.1352090528471812, stance_knee: 0.987087196359087, swing_knee: 1.0527519145121627, stance_ankle: 0.9702619225533125, swing_ankle: 0.9721055807553299, hip_adduction: 1.010640679809198}
    pd_gains:
      upper_body: {kp: 36.84692991950504, kd: 1.069350564404207}
      inter_leg: {kp: 28.0871017980115, kd: 0.2658218674887355}
      stance_knee: {kp: 39.61179853174522, kd: 1.2556461445415474}
      swing_knee: {kp: 2.702133262314087, kd: 0.07281217424168346}
      stance_ankle: {kp: 34.38228482734235, kd: 0.4633238596771715}
      swing_ankle: {kp: 6.684819906688116, kd: 0.45102142569649417}
      hip_adduction: {kp: 15.589814001118624, kd: 1.0669543536528947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14471502136440292, phi_a_st: 0.08007293744803533, dphi_b: -0.14030281755975071, dphi_k_st: 0.08095588596630424, dphi_k_sw: 0.09077001909822946, dphi_a_st: -0.05862980613659457, bias: -0.2435465611879528}
      inter_leg: {phi_t_st: 0.14984102204781005, phi_il: 0.07374047397558652, phi_k_st: 0.028708771184933077, phi_k_sw: -0.05232320624402821, phi_a_st: 0.008204029414717061, dphi_il: -0.2494882663044108, bias: 0.6871446790571645}
      stance_knee: {phi_k_st: -0.14389190921446018, dphi_k_st: 0.026000176423303847, bias: 0.12166357136294967}
      swing_knee: {phi_k_sw: 0.06710534497792273, dphi_k_sw: -0.06356601984468921, bias: -0.07897939054238577}
      stance_ankle: {phi_b: -0.044437041175203806, phi_k_st: -0.05350370842193126, phi_a_st: 0.1857098768388292, phi_a_sw: 0.12085639276866862, dphi_t_st: 0.027309353825231093, dphi_il: 0.06345450714921766, dphi_k_st: -0.13559936314905519, dphi_a_st: -0.013637483031151488, dphi_a_sw: 0.05383275298195398, bias: -0.3859720067283308}
      swing_ankle: {phi_a_sw: -0.05077444348748057, dphi_a_sw: 0.013932155352050595, bias: -0.03566761561840247}
      hip_adduction: {phi_a_st: 0.055307751594454176, dphi_a_st: 0.038260845121609446, phi_roll: -0.021577787011230413, phi_yaw: -0.08621414803945797, phi_add: 0.10746349505578134, dphi_roll: 0.24735725775510903, dphi_yaw: 0.05935289879140447, dphi_add: 0.024316783858520468, bias: 0.15276266271408923}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9583535501538522, inter_leg: 1.1151914562091254, stance_knee: 0.9974622579415389, swing_knee: 1.0626823162321983, stance_ankle: 0.9590635897074434, swing_ankle: 0.9766034676919088, hip_adduction: 1.0093620871389013}
    pd_gains:
      upper_body: {kp: 36.85371493835456, kd: 1.0950480185869806}
      inter_leg: {kp: 28.02890042392547, kd: 0.24547200669480482}
      stance_knee: {kp: 39.646339245370584, kd: 1.2819941792841072}
      swing_knee: {kp: 2.6753761250726673, kd: 0.073052998329215}
      stance_ankle: {kp: 34.412517248721905, kd: 0.441876477878182}
      swing_ankle: {kp: 6.716412953464973, kd: 0.4452699514906096}
      hip_adduction: {kp: 15.58266945957377, kd: 1.0745312506814841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.135901208311749, phi_a_st: 0.08082732442726348, dphi_b: -0.11009869847489516, dphi_k_st: 0.10460983401558052, dphi_k_sw: 0.10966855104645037, dphi_a_st: -0.06700617228025922, bias: -0.23485791444308907}
      inter_leg: {phi_t_st: 0.12682831041694387, phi_il: 0.058440850482485755, phi_k_st: 0.0318981161817325, phi_k_sw: -0.08175392245348645, phi_a_st: 0.03168250538206076, dphi_il: -0.256896264275591, bias: 0.7369848904548915}
      stance_knee: {phi_k_st: -0.10885124887085626, dphi_k_st: 0.017508737125461325, bias: 0.13595037713609365}
      swing_knee: {phi_k_sw: 0.09224954129036231, dphi_k_sw: -0.02139198914670051, bias: -0.12302257133299653}
      stance_ankle: {phi_b: -0.018491486781158896, phi_k_st: -0.07261250053327556, phi_a_st: 0.17302800533050702, phi_a_sw: 0.13232319362409362, dphi_t_st: 0.03683976535936021, dphi_il: 0.07489916427382236, dphi_k_st: -0.15453385653054294, dphi_a_st: 0.010215120182224698, dphi_a_sw: 0.04567058642898959, bias: -0.4006161582698481}
      swing_ankle: {phi_a_sw: -0.10632100903891092, dphi_a_sw: 0.04193427962715897, bias: -0.03651760383911064}
      hip_adduction: {phi_a_st: 0.06976178775342629, dphi_a_st: 0.06731250796220038, phi_roll: -0.010226194352566779, phi_yaw: -0.10091938722119169, phi_add: 0.05366718078791752, dphi_roll: 0.3000664307256709, dphi_yaw: 0.05176296764111862, dphi_add: 0.041788695367834076, bias: 0.1798182714194546}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9278625837649948, inter_leg: 1.1371255547921117, stance_knee: 0.980644801576624, swing_knee: 1.0474403074921266, stance_ankle: 0.9861634753617115, swing_ankle: 0.9821519435612349, hip_adduction: 1.0684079871821308}
    pd_gains:
      upper_body: {kp: 36.85364013166563, kd: 1.08913395675118}
      inter_leg: {kp: 28.07703210467179, kd: 0.25670039300252984}
      stance_knee: {kp: 39.58961533440559, kd: 1.2883768774117743}
      swing_knee: {kp: 2.6851180509210058, kd: 0.06898681129200318}
      stance_ankle: {kp: 34.41941434805525, kd: 0.46021549954405305}
      swing_ankle: {kp: 6.7033595128903425, kd: 0.4551321556913512}
      hip_adduction: {kp: 15.575791427034522, kd: 1.0880112229695316}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13695659176521177, phi_a_st: 0.07838796351004801, dphi_b: -0.11949053188270625, dphi_k_st: 0.0653218948724344, dphi_k_sw: 0.09519591105696705, dphi_a_st: -0.061402427757755604, bias: -0.23364742868492155}
      inter_leg: {phi_t_st: 0.14052096242275056, phi_il: 0.06513125454856589, phi_k_st: 0.02395961059386484, phi_k_sw: -0.06709789640024127, phi_a_st: 0.011346134302259815, dphi_il: -0.25127470001976265, bias: 0.7197368676741036}
      stance_knee: {phi_k_st: -0.114631693374632, dphi_k_st: 0.07443836438493066, bias: 0.10804305233117532}
      swing_knee: {phi_k_sw: 0.0958552289482786, dphi_k_sw: -0.06934376726071473, bias: -0.09255902291449801}
      stance_ankle: {phi_b: -0.02216591713316969, phi_k_st: -0.059291347532700635, phi_a_st: 0.14504991962201352, phi_a_sw: 0.10781854161638879, dphi_t_st: 0.05702136897852404, dphi_il: 0.06395449182816382, dphi_k_st: -0.14797708807197324, dphi_a_st: -0.0038252573209962056, dphi_a_sw: 0.05207343035541295, bias: -0.4036613294247781}
      swing_ankle: {phi_a_sw: -0.08775653858336852, dphi_a_sw: 0.0538090807178209, bias: -0.02704354155209015}
      hip_adduction: {phi_a_st: 0.0644641587719969, dphi_a_st: 0.05058852789952403, phi_roll: -0.01168893789083891, phi_yaw: -0.08908920944979294, phi_add: 0.09448896353294754, dphi_roll: 0.2999225045155967, dphi_yaw: 0.0635754714141384, dphi_add: 0.057631619741322124, bias: 0.1760494575752583}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9513921395513717, inter_leg: 1.1325334522085369, stance_knee: 1.0207390088515331, swing_knee: 1.059406107577042, stance_ankle: 0.9718763433971241, swing_ankle: 0.9695268033931994, hip_adduction: 1.0086262567285231}
    pd_gains:
      upper_body: {kp: 36.830260056676394, kd: 1.1088728612402219}
      inter_leg: {kp: 28.019414422711183, kd: 0.2478082513543272}
      stance_knee: {kp: 39.62941206557502, kd: 1.2814237319999844}
      swing_knee: {kp: 2.674614432808224, kd: 0.0726722459432796}
      stance_ankle: {kp: 34.42453597692313, kd: 0.44751197579800606}
      swing_ankle: {kp: 6.671868840101336, kd: 0.4458583628225398}
      hip_adduction: {kp: 15.620663296722475, kd: 1.0931624086656142}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1302102978678252, phi_a_st: 0.05872750947585252, dphi_b: -0.11167513628980673, dphi_k_st: 0.0780935699226262, dphi_k_sw: 0.10526212072216282, dphi_a_st: -0.08853865752132833, bias: -0.23064946349659904}
      inter_leg: {phi_t_st: 0.15095686067657124, phi_il: 0.0493563490043962, phi_k_st: 0.03328177196677558, phi_k_sw: -0.07580109675709791, phi_a_st: 0.027840952446073833, dphi_il: -0.2426366520962461, bias: 0.7299752602504818}
      stance_knee: {phi_k_st: -0.1271957385418422, dphi_k_st: 0.024552834676706013, bias: 0.13726686046072284}
      swing_knee: {phi_k_sw: 0.09692710396438738, dphi_k_sw: -0.01077914786060284, bias: -0.1357767234551581}
      stance_ankle: {phi_b: -0.009600467297563045, phi_k_st: -0.07402406254052776, phi_a_st: 0.17014293900599473, phi_a_sw: 0.12299929015688074, dphi_t_st: 0.02573448626378345, dphi_il: 0.06114025489549866, dphi_k_st: -0.1647784930241924, dphi_a_st: 0.013108426970005783, dphi_a_sw: 0.03753537935329072, bias: -0.3934644590538979}
      swing_ankle: {phi_a_sw: -0.10359651129969802, dphi_a_sw: 0.04835159620014393, bias: -0.0382277367712352}
      hip_adduction: {phi_a_st: 0.08243714386246753, dphi_a_st: 0.05913861198124414, phi_roll: -0.016414906739256625, phi_yaw: -0.06377510603956724, phi_add: 0.051317459065929195, dphi_roll: 0.29337557520653146, dphi_yaw: 0.04902572525476895, dphi_add: 0.04513928331820016, bias: 0.15930276067970786}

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
    learning_rates: {upper_body: 0.9389287057413856, inter_leg: 1.1330259556698505, stance_knee: 0.9801488740239211, swing_knee: 1.0434244572410165, stance_ankle: 1.0176469972355624, swing_ankle: 0.9897076692672313, hip_adduction: 0.9830518786455575}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.1098765691679378}
      inter_leg: {kp: 28.08306912267012, kd: 0.24328232650021936}
      stance_knee: {kp: 39.60684881631275, kd: 1.2637514911015189}
      swing_knee: {kp: 2.673176681094333, kd: 0.0908729709099869}
      stance_ankle: {kp: 34.386314812, kd: 0.4683915279778414}
      swing_ankle: {kp: 6.690286330892142, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.613636908917215, kd: 1.1068248866676735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.08709647425578815, dphi_b: -0.12159081563381208, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09293169069083582, bias: -0.2167791865842635}
      inter_leg: {phi_t_st: 0.1412400164195516, phi_il: 0.056366057538226474, phi_k_st: 0.03888531284618384, phi_k_sw: -0.04795528575335044, phi_a_st: 0.013296585933702205, dphi_il: -0.24835986828127482, bias: 0.7221033293141169}
      stance_knee: {phi_k_st: -0.13633417632036615, dphi_k_st: 0.046227326214748767, bias: 0.13451276078220034}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.06836277751149358, bias: -0.07643230832297472}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.04885215680791329, phi_a_st: 0.1697085635193521, phi_a_sw: 0.14545790030796704, dphi_t_st: 0.03676397702106543, dphi_il: 0.06516600502329147, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.0031712893658247575, dphi_a_sw: 0.04743852577716944, bias: -0.4129586591927064}
      swing_ankle: {phi_a_sw: -0.04038674355262077, dphi_a_sw: 0.05284875269699645, bias: -0.03276269666735213}
      hip_adduction: {phi_a_st: 0.00795980745782095, dphi_a_st: 0.05255623787831988, phi_roll: -0.0305330982384084, phi_yaw: -0.053047059523409185, phi_add: 0.04828380424143457, dphi_roll: 0.2603426792849063, dphi_yaw: 0.07129480004161744, dphi_add: 0.06413812175962938, bias: 0.14961246866120145}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957807625310556, inter_leg: 1.1557853637547637, stance_knee: 0.9990196255443501, swing_knee: 1.0730113986948728, stance_ankle: 0.9771090511852972, swing_ankle: 0.9760521325733268, hip_adduction: 0.9997144632850069}
    pd_gains:
      upper_body: {kp: 36.84536120344891, kd: 1.1000272453112767}
      inter_leg: {kp: 28.09050428560425, kd: 0.31260448689467374}
      stance_knee: {kp: 39.65434394523133, kd: 1.2729002083108507}
      swing_knee: {kp: 2.7200566750408393, kd: 0.08530618631214618}
      stance_ankle: {kp: 34.437931903888646, kd: 0.4331075334973327}
      swing_ankle: {kp: 6.703099374349922, kd: 0.4148359020343668}
      hip_adduction: {kp: 15.562023980021886, kd: 1.0617703181091467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15402112371755658, phi_a_st: 0.08973618414014496, dphi_b: -0.15390712160057646, dphi_k_st: 0.07416420550629765, dphi_k_sw: 0.08398284499004921, dphi_a_st: -0.06906875885340757, bias: -0.24190713511882053}
      inter_leg: {phi_t_st: 0.13728917981708091, phi_il: 0.08637919704942772, phi_k_st: 0.017630735383746772, phi_k_sw: -0.07272094985226032, phi_a_st: 0.03143856328385624, dphi_il: -0.26554195574241996, bias: 0.7338659433936217}
      stance_knee: {phi_k_st: -0.11969889593391085, dphi_k_st: 0.032099336810203535, bias: 0.09004713911918813}
      swing_knee: {phi_k_sw: 0.09359334917774954, dphi_k_sw: -0.04844874060170676, bias: -0.11270330723035406}
      stance_ankle: {phi_b: -0.02263379633478637, phi_k_st: -0.06267790564657043, phi_a_st: 0.17685164901650594, phi_a_sw: 0.1457444138469991, dphi_t_st: 0.040239218379000324, dphi_il: 0.07323395632572473, dphi_k_st: -0.16597060908617076, dphi_a_st: -0.019662601580169865, dphi_a_sw: 0.03203188639092096, bias: -0.4042321030072859}
      swing_ankle: {phi_a_sw: -0.03790704694488393, dphi_a_sw: 0.02591194082726237, bias: -0.00785164044780429}
      hip_adduction: {phi_a_st: 0.062078232183542914, dphi_a_st: 0.03914679460872351, phi_roll: -0.02772634001392893, phi_yaw: -0.08343712302379923, phi_add: 0.1013173906827432, dphi_roll: 0.2647509323608996, dphi_yaw: 0.053335507020140734, dphi_add: 0.04451548362813578, bias: 0.18635084089634985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1364312668205356, stance_knee: 1.0321246099559294, swing_knee: 1.0619464095987619, stance_ankle: 1.0177753426182787, swing_ankle: 0.9841581394691744, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.84908018116064, kd: 1.0961139663995365}
      inter_leg: {kp: 28.068519528161136, kd: 0.26598910585703384}
      stance_knee: {kp: 39.60621345160772, kd: 1.268042214549933}
      swing_knee: {kp: 2.6823967200415884, kd: 0.086572119316323}
      stance_ankle: {kp: 34.45235159161656, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.4446927708144312}
      hip_adduction: {kp: 15.587649412024298, kd: 1.1207850335589762}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13650410625214912, phi_a_st: 0.09722690500129182, dphi_b: -0.1017523727382772, dphi_k_st: 0.04944199788836265, dphi_k_sw: 0.10538698741239862, dphi_a_st: -0.06704485772589958, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.13108494576263469, phi_il: 0.08633459747310256, phi_k_st: 0.005644866578376396, phi_k_sw: -0.050527925888372086, phi_a_st: 0.010408546282019274, dphi_il: -0.235257624100736, bias: 0.717629607761598}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.08926375722547683, dphi_k_sw: -0.07588957630466156, bias: -0.1043855316024997}
      stance_ankle: {phi_b: -0.011596639207632459, phi_k_st: -0.05106935087564013, phi_a_st: 0.176538292186404, phi_a_sw: 0.1429429120282779, dphi_t_st: 0.067093836215429, dphi_il: 0.04860229256913459, dphi_k_st: -0.15765709507469627, dphi_a_st: 0.016595651940485186, dphi_a_sw: 0.06512765264128573, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.10437477266759287, dphi_a_sw: 0.02084437923190105, bias: -0.03477565482589817}
      hip_adduction: {phi_a_st: 0.026504743027791804, dphi_a_st: 0.05881114438070024, phi_roll: -0.0036518857895613743, phi_yaw: -0.09645509498792605, phi_add: 0.038982541154307035, dphi_roll: 0.26293269719570955, dphi_yaw: 0.05226162149105177, dphi_add: 0.013283692097315048, bias: 0.1542188604994571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9350251861040098, inter_leg: 1.1435048171527127, stance_knee: 1.017151381135794, swing_knee: 1.0602001827323029, stance_ankle: 1.012522566455916, swing_ankle: 0.9811146221328079, hip_adduction: 0.9990926000576478}
    pd_gains:
      upper_body: {kp: 36.84178151641094, kd: 1.1035993840170408}
      inter_leg: {kp: 28.025975400135458, kd: 0.2581880873927409}
      stance_knee: {kp: 39.61238693654777, kd: 1.289729716973372}
      swing_knee: {kp: 2.6941464762310963, kd: 0.07731893296926753}
      stance_ankle: {kp: 34.392362480394986, kd: 0.4477943646554014}
      swing_ankle: {kp: 6.6786817347847895, kd: 0.42791803919082505}
      hip_adduction: {kp: 15.625480106468562, kd: 1.09786539948474}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14308409024165542, phi_a_st: 0.05622452994655818, dphi_b: -0.14947069396100895, dphi_k_st: 0.04430058447153906, dphi_k_sw: 0.09781675529843303, dphi_a_st: -0.09582814459179041, bias: -0.2337485415735388}
      inter_leg: {phi_t_st: 0.1548806680410293, phi_il: 0.055273318207932944, phi_k_st: 0.03192761018846003, phi_k_sw: -0.0675153528136845, phi_a_st: 0.030892383716870142, dphi_il: -0.23955615743149256, bias: 0.7165503653679612}
      stance_knee: {phi_k_st: -0.12477496397720211, dphi_k_st: 0.023012780089512637, bias: 0.1277719557309777}
      swing_knee: {phi_k_sw: 0.09185342207041325, dphi_k_sw: -0.017532021050467993, bias: -0.08510372602127336}
      stance_ankle: {phi_b: -0.023739521260816587, phi_k_st: -0.06253033407218776, phi_a_st: 0.1657372709345828, phi_a_sw: 0.1391406346107097, dphi_t_st: 0.029963503351752355, dphi_il: 0.07343116175262894, dphi_k_st: -0.1594569809276623, dphi_a_st: -0.0018575815001108924, dphi_a_sw: 0.03877999568918263, bias: -0.40204675576110965}
      swing_ankle: {phi_a_sw: -0.04548313427738384, dphi_a_sw: 0.025565470339123247, bias: -0.027673110421057023}
      hip_adduction: {phi_a_st: 0.08795551379004538, dphi_a_st: 0.061586180114659335, phi_roll: -0.016412415179181, phi_yaw: -0.07264735446492755, phi_add: 0.0636718750332071, dphi_roll: 0.29242101360931416, dphi_yaw: 0.06324426258715572, dphi_add: 0.06990020826919051, bias: 0.16796785886103666}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9115083404722973, inter_leg: 1.1464426577394184, stance_knee: 0.9846014969205953, swing_knee: 1.0617512670764038, stance_ankle: 0.9614736077871765, swing_ankle: 0.9585665221968321, hip_adduction: 1.0091223311658362}
    pd_gains:
      upper_body: {kp: 36.84808735783819, kd: 1.0991519137467676}
      inter_leg: {kp: 28.022581509863155, kd: 0.24194402376570456}
      stance_knee: {kp: 39.60929627694562, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.06811400902826736}
      stance_ankle: {kp: 34.471222577352655, kd: 0.43774887145851105}
      swing_ankle: {kp: 6.711923475811394, kd: 0.4425994970458481}
      hip_adduction: {kp: 15.61915626899806, kd: 1.0752251833276154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13310156521117836, phi_a_st: 0.07668536361901594, dphi_b: -0.11811620124190184, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10867247453431184, dphi_a_st: -0.06432790943257004, bias: -0.2186241739255215}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.034760634802780875, phi_k_sw: -0.03569346209701401, phi_a_st: 0.02868227690210667, dphi_il: -0.2484064150296961, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13941888090795768, dphi_k_st: 0.02501644475169897, bias: 0.12888955663051022}
      swing_knee: {phi_k_sw: 0.08902253219336048, dphi_k_sw: -0.021210433771672872, bias: -0.12236348470251562}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.06500746036402802, phi_a_st: 0.16691182256594303, phi_a_sw: 0.1338047957338806, dphi_t_st: 0.04488848231675763, dphi_il: 0.07514967289791359, dphi_k_st: -0.15625999229721044, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.038579833473068995, bias: -0.39909395513508805}
      swing_ankle: {phi_a_sw: -0.10497725044135718, dphi_a_sw: 0.041660914212066066, bias: -0.03717703900835295}
      hip_adduction: {phi_a_st: 0.06781558297871748, dphi_a_st: 0.07422101882113301, phi_roll: -0.014670737550546903, phi_yaw: -0.08013668263233426, phi_add: 0.06073511211320858, dphi_roll: 0.30263496066903595, dphi_yaw: 0.06311101089607307, dphi_add: 0.0685780318010988, bias: 0.17086901231273094}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9070039216811819, inter_leg: 1.1243493503408382, stance_knee: 1.0173125618316996, swing_knee: 1.0753101761273676, stance_ankle: 1.0222855975430951, swing_ankle: 0.9777294330102512, hip_adduction: 1.0228969539390236}
    pd_gains:
      upper_body: {kp: 36.83741161674352, kd: 1.1037559434377582}
      inter_leg: {kp: 28.02564299091932, kd: 0.24563525853590212}
      stance_knee: {kp: 39.6574157026737, kd: 1.2710760513789408}
      swing_knee: {kp: 2.6808471493984496, kd: 0.08015485434469613}
      stance_ankle: {kp: 34.45772106532011, kd: 0.4664739464626576}
      swing_ankle: {kp: 6.682842185399145, kd: 0.4179873945351464}
      hip_adduction: {kp: 15.619710546645956, kd: 1.0942995090135914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13657205244682347, phi_a_st: 0.05439128004149241, dphi_b: -0.1014147695384193, dphi_k_st: 0.05596429457066479, dphi_k_sw: 0.1034718100623625, dphi_a_st: -0.06620911007134686, bias: -0.21698283949417702}
      inter_leg: {phi_t_st: 0.18253697121566326, phi_il: 0.05780538378475968, phi_k_st: 0.006973746402628594, phi_k_sw: -0.06375893164440584, phi_a_st: 0.03636577154906714, dphi_il: -0.2803958502426675, bias: 0.7257812560122076}
      stance_knee: {phi_k_st: -0.13215939982670646, dphi_k_st: 0.0319190027768809, bias: 0.13162866968431658}
      swing_knee: {phi_k_sw: 0.08845493775545313, dphi_k_sw: -0.06686191743845418, bias: -0.10014120990195256}
      stance_ankle: {phi_b: -0.03998572684732907, phi_k_st: -0.03746290968728927, phi_a_st: 0.1782966949974369, phi_a_sw: 0.14623659283989307, dphi_t_st: 0.03530278927572087, dphi_il: 0.06692332018421648, dphi_k_st: -0.16485949326889615, dphi_a_st: -0.012108762990201048, dphi_a_sw: 0.06016887870061212, bias: -0.4268520441938207}
      swing_ankle: {phi_a_sw: -0.10223058697782268, dphi_a_sw: 0.07028135653744827, bias: -0.03936378645159053}
      hip_adduction: {phi_a_st: 0.07465856328444481, dphi_a_st: 0.06216382381090344, phi_roll: -0.010242462237550784, phi_yaw: -0.07364956132805066, phi_add: 0.07485828617255558, dphi_roll: 0.27149349147550506, dphi_yaw: 0.07237002939412297, dphi_add: 0.015030401192019822, bias: 0.17266972297321267}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9471013687025237, inter_leg: 1.1596331982311812, stance_knee: 1.0053789756703315, swing_knee: 1.0614404930007362, stance_ankle: 1.0019279553086613, swing_ankle: 0.9757081988082418, hip_adduction: 1.0236522185685075}
    pd_gains:
      upper_body: {kp: 36.84557472713578, kd: 1.0815883477225627}
      inter_leg: {kp: 28.067166666157025, kd: 0.23858602380092092}
      stance_knee: {kp: 39.610582936880895, kd: 1.2922264371987497}
      swing_knee: {kp: 2.676950001946934, kd: 0.08774612154411243}
      stance_ankle: {kp: 34.44707693908752, kd: 0.471627798677951}
      swing_ankle: {kp: 6.680820851953805, kd: 0.42363069115073604}
      hip_adduction: {kp: 15.564281484068319, kd: 1.1179715538459494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15654510108466516, phi_a_st: 0.10316396074902738, dphi_b: -0.11899595407956204, dphi_k_st: 0.06721337698684036, dphi_k_sw: 0.11489957561473352, dphi_a_st: -0.07411071494824177, bias: -0.22978915426601285}
      inter_leg: {phi_t_st: 0.17336726288141252, phi_il: 0.052714917825594294, phi_k_st: 0.015022288220278153, phi_k_sw: -0.06907378762266217, phi_a_st: 0.028584138546206353, dphi_il: -0.23600176470722595, bias: 0.721911182937415}
      stance_knee: {phi_k_st: -0.13624356674529778, dphi_k_st: 0.06773665938928067, bias: 0.13049845791872863}
      swing_knee: {phi_k_sw: 0.08594065482217776, dphi_k_sw: -0.07447161274577596, bias: -0.057186949592492334}
      stance_ankle: {phi_b: -0.009560889344181134, phi_k_st: -0.06633998282783403, phi_a_st: 0.15895936460499577, phi_a_sw: 0.15524074064681323, dphi_t_st: 0.020937868412798807, dphi_il: 0.05881319167324778, dphi_k_st: -0.1732944043134373, dphi_a_st: 0.006333329159282174, dphi_a_sw: 0.04399261500426611, bias: -0.3944235350260862}
      swing_ankle: {phi_a_sw: -0.05427831633695146, dphi_a_sw: 0.01857157725613584, bias: -0.04449292896783294}
      hip_adduction: {phi_a_st: 0.06172170412007664, dphi_a_st: 0.06965571129601444, phi_roll: -0.0271158703540628, phi_yaw: -0.07906059009137814, phi_add: 0.10235354224613784, dphi_roll: 0.3010771419538756, dphi_yaw: 0.056081219339635724, dphi_add: 0.049448340357818095, bias: 0.16514278629799634}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96670887354496, inter_leg: 1.1279930823237814, stance_knee: 0.9849703829894911, swing_knee: 1.0522954395764763, stance_ankle: 0.9606927217762775, swing_ankle: 0.98232640896195, hip_adduction: 1.0343013967154338}
    pd_gains:
      upper_body: {kp: 36.849671202352965, kd: 1.0969909320031561}
      inter_leg: {kp: 28.076145313965775, kd: 0.27660236917065406}
      stance_knee: {kp: 39.60996082794882, kd: 1.2611564317643067}
      swing_knee: {kp: 2.698153865502376, kd: 0.07375890416273055}
      stance_ankle: {kp: 34.43235466031352, kd: 0.47043138891299374}
      swing_ankle: {kp: 6.681977068803735, kd: 0.42637109800548156}
      hip_adduction: {kp: 15.587119886668505, kd: 1.1113083666636372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14277729706380785, phi_a_st: 0.094658775825443, dphi_b: -0.15096939567477352, dphi_k_st: 0.08717191260119528, dphi_k_sw: 0.11508350114475129, dphi_a_st: -0.05393442013964833, bias: -0.2160040670553148}
      inter_leg: {phi_t_st: 0.15282737797935386, phi_il: 0.08057874149579156, phi_k_st: 0.015774979856478136, phi_k_sw: -0.050064191245866, phi_a_st: 0.020844693366839508, dphi_il: -0.2534512306974426, bias: 0.6990131835004837}
      stance_knee: {phi_k_st: -0.1420196907482348, dphi_k_st: 0.003684822570490195, bias: 0.12400410443488089}
      swing_knee: {phi_k_sw: 0.09088909962153438, dphi_k_sw: -0.016113081193750958, bias: -0.08030335102719767}
      stance_ankle: {phi_b: 0.004818528767556491, phi_k_st: -0.04964451819381494, phi_a_st: 0.15323874347856817, phi_a_sw: 0.13816485784392205, dphi_t_st: 0.05369149257783215, dphi_il: 0.0679597586865104, dphi_k_st: -0.17944119141685808, dphi_a_st: 0.020457336344158188, dphi_a_sw: 0.05865253766323132, bias: -0.39478971286881437}
      swing_ankle: {phi_a_sw: -0.07623566998379457, dphi_a_sw: 0.019998012714810998, bias: -0.008177820418989273}
      hip_adduction: {phi_a_st: 0.07078120136818018, dphi_a_st: 0.048572015697587574, phi_roll: -0.03713826608341986, phi_yaw: -0.08052673997595355, phi_add: 0.08762584636955073, dphi_roll: 0.29646554769219663, dphi_yaw: 0.05559934291379432, dphi_add: 0.032242533258459126, bias: 0.17843551539087357}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232574948137668, inter_leg: 1.1013077861607636, stance_knee: 1.0026133721241328, swing_knee: 1.0622360003107245, stance_ankle: 0.9684856500530684, swing_ankle: 0.9764764330134008, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0717806353509962}
      inter_leg: {kp: 28.070908663116263, kd: 0.25917140111935516}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.6800281043223255, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.44261140782621, kd: 0.4683915279778414}
      swing_ankle: {kp: 6.680643482730796, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.578361075359194, kd: 1.1108104282348168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.08889479298125477, dphi_b: -0.12159081563381208, dphi_k_st: 0.06437765750586309, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09062840520622331, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.05015472818947939, phi_k_st: 0.033679363002554856, phi_k_sw: -0.07544521124631309, phi_a_st: 0.013296585933702205, dphi_il: -0.24291304316825377, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.04885215680791329, phi_a_st: 0.14244862074536793, phi_a_sw: 0.12520914157347715, dphi_t_st: 0.03676397702106543, dphi_il: 0.056455443612224036, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.04743852577716944, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.06312177395282101, dphi_a_sw: 0.05284875269699645, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.08951643847554341, phi_roll: -0.027571652981323757, phi_yaw: -0.09195845393660053, phi_add: 0.05630244727349569, dphi_roll: 0.2603426792849063, dphi_yaw: 0.06972399661707372, dphi_add: 0.04952287973470605, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429112831465408, inter_leg: 1.1445003750350613, stance_knee: 0.9739956763819367, swing_knee: 1.0565814246332568, stance_ankle: 0.9753640589298568, swing_ankle: 0.9497976399768392, hip_adduction: 0.9992692122869267}
    pd_gains:
      upper_body: {kp: 36.841518531607804, kd: 1.1029842332501039}
      inter_leg: {kp: 28.019618609488855, kd: 0.24845758395755532}
      stance_knee: {kp: 39.64027958021789, kd: 1.2683973470657715}
      swing_knee: {kp: 2.6846160095402083, kd: 0.062380404132956216}
      stance_ankle: {kp: 34.43277565835024, kd: 0.4507187793527923}
      swing_ankle: {kp: 6.663810841386694, kd: 0.4350692697643497}
      hip_adduction: {kp: 15.622958772114812, kd: 1.1127175011282378}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13078702906529563, phi_a_st: 0.056951942895572705, dphi_b: -0.12237988176625934, dphi_k_st: 0.043293912000951104, dphi_k_sw: 0.10581377019514022, dphi_a_st: -0.09982899520761361, bias: -0.229744686855381}
      inter_leg: {phi_t_st: 0.15206737791692784, phi_il: 0.05718578114509879, phi_k_st: 0.019441146222002003, phi_k_sw: -0.03634479859770484, phi_a_st: 0.02855894411537373, dphi_il: -0.2561704882130718, bias: 0.7168324707204828}
      stance_knee: {phi_k_st: -0.13766082072857921, dphi_k_st: 0.02737674783184181, bias: 0.12350354747638034}
      swing_knee: {phi_k_sw: 0.09583968489499388, dphi_k_sw: -0.0261828566147562, bias: -0.0709466986142563}
      stance_ankle: {phi_b: -0.012328978320053327, phi_k_st: -0.05980784125378026, phi_a_st: 0.16921906439057574, phi_a_sw: 0.1458940808521688, dphi_t_st: 0.047992214865096174, dphi_il: 0.08843035431092669, dphi_k_st: -0.1614803252315099, dphi_a_st: 0.011210408079243216, dphi_a_sw: 0.03992489995598657, bias: -0.4050150408456563}
      swing_ankle: {phi_a_sw: -0.045566547913703424, dphi_a_sw: 0.028137581741512534, bias: -0.01809599353826867}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.05708587765897694, phi_roll: -0.01785185244871326, phi_yaw: -0.07169716942643281, phi_add: 0.06693244009904124, dphi_roll: 0.3002867086457104, dphi_yaw: 0.06906790600374636, dphi_add: 0.06944091857311312, bias: 0.1628971971268852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8994954276236462, inter_leg: 1.1298775319249639, stance_knee: 0.9780022520486349, swing_knee: 1.0497075937549505, stance_ankle: 0.9991724934286912, swing_ankle: 0.9841581394691744, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.85502014859335, kd: 1.0917384854169156}
      inter_leg: {kp: 28.07704925358322, kd: 0.2525152510976166}
      stance_knee: {kp: 39.62028830743084, kd: 1.2596993205927678}
      swing_knee: {kp: 2.685138508570941, kd: 0.08039527615209965}
      stance_ankle: {kp: 34.45235159161656, kd: 0.46445657843438254}
      swing_ankle: {kp: 6.6882918244588145, kd: 0.44717374348230055}
      hip_adduction: {kp: 15.580015307593245, kd: 1.118475314104129}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13650410625214912, phi_a_st: 0.08695368513938352, dphi_b: -0.12243095784244357, dphi_k_st: 0.08073509998694045, dphi_k_sw: 0.10476891148868486, dphi_a_st: -0.06704485772589958, bias: -0.22097769538126522}
      inter_leg: {phi_t_st: 0.1797372126948297, phi_il: 0.08633459747310256, phi_k_st: 0.005644866578376396, phi_k_sw: -0.058455337332340235, phi_a_st: -0.011500990444189067, dphi_il: -0.24060950291632638, bias: 0.717629607761598}
      stance_knee: {phi_k_st: -0.1354445322378409, dphi_k_st: 0.036822024343038884, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.0757005581661921, dphi_k_sw: -0.06134933929602397, bias: -0.1043855316024997}
      stance_ankle: {phi_b: -0.03382317586082057, phi_k_st: -0.04823139584820784, phi_a_st: 0.14396329513570585, phi_a_sw: 0.1429429120282779, dphi_t_st: 0.037524528401103534, dphi_il: 0.07600213421372524, dphi_k_st: -0.16686737381446293, dphi_a_st: 0.016595651940485186, dphi_a_sw: 0.05789941917703741, bias: -0.3845236535183162}
      swing_ankle: {phi_a_sw: -0.10437477266759287, dphi_a_sw: 0.007795743277147729, bias: -0.029552014005374702}
      hip_adduction: {phi_a_st: 0.026504743027791804, dphi_a_st: 0.0766576155643625, phi_roll: -0.0036518857895613743, phi_yaw: -0.09606743138328387, phi_add: 0.0975956808359515, dphi_roll: 0.26293269719570955, dphi_yaw: 0.05226162149105177, dphi_add: 0.013283692097315048, bias: 0.1555957069697525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320382276856584, inter_leg: 1.1355444111726147, stance_knee: 0.9825554875859852, swing_knee: 1.0465379709538474, stance_ankle: 1.0176469972355624, swing_ankle: 0.9849158966959758, hip_adduction: 0.9900990793908544}
    pd_gains:
      upper_body: {kp: 36.858291133540185, kd: 1.1098765691679378}
      inter_leg: {kp: 28.089133689798203, kd: 0.24328232650021936}
      stance_knee: {kp: 39.60684881631275, kd: 1.2922741092387586}
      swing_knee: {kp: 2.673176681094333, kd: 0.0908729709099869}
      stance_ankle: {kp: 34.386314812, kd: 0.4379171698820794}
      swing_ankle: {kp: 6.690286330892142, kd: 0.4444050784540477}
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
      upper_body: {phi_b: 0.12984047690799255, phi_a_st: 0.07856094207170272, dphi_b: -0.13618184426988691, dphi_k_st: 0.06536347329791974, dphi_k_sw: 0.09790640243595751, dphi_a_st: -0.09293169069083582, bias: -0.2126557511320218}
      inter_leg: {phi_t_st: 0.14604227876870585, phi_il: 0.056366057538226474, phi_k_st: 0.017234456533168817, phi_k_sw: -0.04795528575335044, phi_a_st: -0.009232921688723127, dphi_il: -0.27740163448706606, bias: 0.709383452625257}
      stance_knee: {phi_k_st: -0.13633417632036615, dphi_k_st: 0.030519446349200723, bias: 0.13451276078220034}
      swing_knee: {phi_k_sw: 0.09954014933574591, dphi_k_sw: -0.07713800760739982, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.026293854604888554, phi_k_st: -0.06825650747766443, phi_a_st: 0.1697085635193521, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.02804199641023863, dphi_il: 0.06516600502329147, dphi_k_st: -0.18791722398796742, dphi_a_st: -0.005605303771027749, dphi_a_sw: 0.04187683831461704, bias: -0.3991948483791879}
      swing_ankle: {phi_a_sw: -0.04418589353323274, dphi_a_sw: 0.06057522192243652, bias: -0.03276269666735213}
      hip_adduction: {phi_a_st: 0.07369917297583829, dphi_a_st: 0.04353548924740128, phi_roll: -0.0305330982384084, phi_yaw: -0.0886293391651904, phi_add: 0.09969850859106488, dphi_roll: 0.28106572977502986, dphi_yaw: 0.061451902589438515, dphi_add: 0.06413812175962938, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8994954276236462, inter_leg: 1.1464426577394184, stance_knee: 0.9780022520486349, swing_knee: 1.0619464095987619, stance_ankle: 0.9991724934286912, swing_ankle: 0.9585665221968321, hip_adduction: 1.017132848559291}
    pd_gains:
      upper_body: {kp: 36.84808735783819, kd: 1.0807842848082412}
      inter_leg: {kp: 28.022581509863155, kd: 0.24194402376570456}
      stance_knee: {kp: 39.65444270851342, kd: 1.268042214549933}
      swing_knee: {kp: 2.6823967200415884, kd: 0.07096442810456441}
      stance_ankle: {kp: 34.471222577352655, kd: 0.46644011635261856}
      swing_ankle: {kp: 6.659532038289155, kd: 0.4446927708144312}
      hip_adduction: {kp: 15.585880990538971, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.09722690500129182, dphi_b: -0.1017523727382772, dphi_k_st: 0.08073509998694045, dphi_k_sw: 0.10476891148868486, dphi_a_st: -0.09702548184006551, bias: -0.2186241739255215}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.08633459747310256, phi_k_st: 0.0213735070721882, phi_k_sw: -0.06330797419707294, phi_a_st: -0.011500990444189067, dphi_il: -0.2484064150296961, bias: 0.717629607761598}
      stance_knee: {phi_k_st: -0.13941888090795768, dphi_k_st: 0.036822024343038884, bias: 0.13190673251206625}
      swing_knee: {phi_k_sw: 0.08926375722547683, dphi_k_sw: -0.07195300327903316, bias: -0.07648081573015898}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05888687962012085, phi_a_st: 0.176538292186404, phi_a_sw: 0.1429429120282779, dphi_t_st: 0.067093836215429, dphi_il: 0.04860229256913459, dphi_k_st: -0.16686737381446293, dphi_a_st: 0.016595651940485186, dphi_a_sw: 0.040741925911637174, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.0656590333654169, bias: -0.03477565482589817}
      hip_adduction: {phi_a_st: 0.026504743027791804, dphi_a_st: 0.07780675591871092, phi_roll: -0.0036518857895613743, phi_yaw: -0.05363250562992713, phi_add: 0.07194357399535335, dphi_roll: 0.26293269719570955, dphi_yaw: 0.06311101089607307, dphi_add: 0.013283692097315048, bias: 0.1452978033518511}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9335584383018328, inter_leg: 1.138627082283172, stance_knee: 0.9895507242519214, swing_knee: 1.0627790171581308, stance_ankle: 0.9629967668588626, swing_ankle: 0.9748657438722934, hip_adduction: 1.035185517900847}
    pd_gains:
      upper_body: {kp: 36.86643719982863, kd: 1.088034198928677}
      inter_leg: {kp: 28.087762524370284, kd: 0.2682335792979346}
      stance_knee: {kp: 39.6442238387847, kd: 1.2899863918738048}
      swing_knee: {kp: 2.6902030362537293, kd: 0.06991147276277414}
      stance_ankle: {kp: 34.46151900869396, kd: 0.4746999601790432}
      swing_ankle: {kp: 6.675112216747857, kd: 0.4500344067217019}
      hip_adduction: {kp: 15.589216555817606, kd: 1.1157011010760658}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1451822130352997, phi_a_st: 0.10265846412457111, dphi_b: -0.12068687456480882, dphi_k_st: 0.07989251782869145, dphi_k_sw: 0.11638620438888476, dphi_a_st: -0.08016489855138849, bias: -0.24026957004496716}
      inter_leg: {phi_t_st: 0.16376979208487527, phi_il: 0.07143227512212912, phi_k_st: 0.01398640469410487, phi_k_sw: -0.05814563911218646, phi_a_st: 0.01402803978520157, dphi_il: -0.23645771769338203, bias: 0.740269815010048}
      stance_knee: {phi_k_st: -0.1395185417183948, dphi_k_st: 0.055821915611522215, bias: 0.13046297927812334}
      swing_knee: {phi_k_sw: 0.09896633467199407, dphi_k_sw: -0.076966256689172, bias: -0.08130284125429056}
      stance_ankle: {phi_b: -0.026663754887894176, phi_k_st: -0.05248214945897158, phi_a_st: 0.14391035183621512, phi_a_sw: 0.13286605810112495, dphi_t_st: 0.029171005453399738, dphi_il: 0.060642131526764585, dphi_k_st: -0.1720687403136119, dphi_a_st: -0.008430784953628062, dphi_a_sw: 0.04798393631035633, bias: -0.40753835611953876}
      swing_ankle: {phi_a_sw: -0.04617650564309224, dphi_a_sw: 0.023498109289266197, bias: -0.028855214140933675}
      hip_adduction: {phi_a_st: 0.014303047211835902, dphi_a_st: 0.1276621977631122, phi_roll: -0.02277420369326759, phi_yaw: -0.08474361972211063, phi_add: 0.10143507186701696, dphi_roll: 0.2966675803265907, dphi_yaw: 0.060287206760721974, dphi_add: 0.026320384624771744, bias: 0.15691852576181609}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9684482141445931, inter_leg: 1.1486345723094646, stance_knee: 1.001391769885794, swing_knee: 1.0438733188036262, stance_ankle: 0.9682167529139766, swing_ankle: 0.9858454916307847, hip_adduction: 1.006603959395327}
    pd_gains:
      upper_body: {kp: 36.847887133023555, kd: 1.0911352029999846}
      inter_leg: {kp: 28.034074998369206, kd: 0.26385894100710033}
      stance_knee: {kp: 39.61858582121145, kd: 1.2686411596485312}
      swing_knee: {kp: 2.671278264116474, kd: 0.059578698836067145}
      stance_ankle: {kp: 34.43079360468134, kd: 0.43958533136606}
      swing_ankle: {kp: 6.683211968099216, kd: 0.47598138502156884}
      hip_adduction: {kp: 15.61799230713443, kd: 1.087086911897494}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1497345475818665, phi_a_st: 0.06296419169880055, dphi_b: -0.16082067375388498, dphi_k_st: 0.07965185145675274, dphi_k_sw: 0.11005596007149815, dphi_a_st: -0.0620904313091677, bias: -0.23858413411226986}
      inter_leg: {phi_t_st: 0.15839487650764322, phi_il: 0.06704964046213605, phi_k_st: 0.028088810118773573, phi_k_sw: -0.07081241524917385, phi_a_st: 0.030903113954168584, dphi_il: -0.2408248984634422, bias: 0.7215465960618511}
      stance_knee: {phi_k_st: -0.12113119061309695, dphi_k_st: 0.02405076664599736, bias: 0.1347693837446516}
      swing_knee: {phi_k_sw: 0.09160207121031694, dphi_k_sw: -0.03230199016482523, bias: -0.08350507562321038}
      stance_ankle: {phi_b: -0.030348686306555652, phi_k_st: -0.07141148995044033, phi_a_st: 0.15703423717848256, phi_a_sw: 0.12812068182993547, dphi_t_st: 0.02963723856607841, dphi_il: 0.06278811084091225, dphi_k_st: -0.1667494751120264, dphi_a_st: -0.01809292813530696, dphi_a_sw: 0.041860164718888544, bias: -0.4048086103038043}
      swing_ankle: {phi_a_sw: -0.1157265137296454, dphi_a_sw: 0.04918684417343979, bias: -0.0604903259626209}
      hip_adduction: {phi_a_st: 0.08123071401443681, dphi_a_st: 0.11800276451605309, phi_roll: -0.01906980165364037, phi_yaw: -0.07943531461106182, phi_add: 0.05824973385243904, dphi_roll: 0.29658322865165837, dphi_yaw: 0.07890400734487367, dphi_add: 0.022779695746846552, bias: 0.1700196003715758}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9473787108568713, inter_leg: 1.147999440495959, stance_knee: 1.0017597839478247, swing_knee: 1.0487846447665272, stance_ankle: 1.01112164141777, swing_ankle: 0.9942803553427136, hip_adduction: 0.9932480885397809}
    pd_gains:
      upper_body: {kp: 36.83497591915498, kd: 1.1093140728610316}
      inter_leg: {kp: 28.020620468821544, kd: 0.2488309114964498}
      stance_knee: {kp: 39.620214928731755, kd: 1.2940458939062163}
      swing_knee: {kp: 2.6987270678215163, kd: 0.06423735284338547}
      stance_ankle: {kp: 34.390317287760986, kd: 0.4361141700378296}
      swing_ankle: {kp: 6.680285844767916, kd: 0.4022521326442065}
      hip_adduction: {kp: 15.618788526776097, kd: 1.0977822334184066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13646342341870282, phi_a_st: 0.06866634705112552, dphi_b: -0.1474202917000843, dphi_k_st: 0.07864267712434198, dphi_k_sw: 0.1050901501016823, dphi_a_st: -0.10474032575714103, bias: -0.24047442817496972}
      inter_leg: {phi_t_st: 0.15455774312658307, phi_il: 0.046086271198318235, phi_k_st: 0.024423346867782546, phi_k_sw: -0.08017490005548124, phi_a_st: 0.033375461382215976, dphi_il: -0.24456898826901582, bias: 0.7084520724344572}
      stance_knee: {phi_k_st: -0.1294761378392319, dphi_k_st: 0.02699178161274465, bias: 0.12027036251198357}
      swing_knee: {phi_k_sw: 0.08232560523090439, dphi_k_sw: -0.029990664566235673, bias: -0.09204839311213796}
      stance_ankle: {phi_b: -0.019819285872042708, phi_k_st: -0.07272736393553172, phi_a_st: 0.16395735847888473, phi_a_sw: 0.13956484302282532, dphi_t_st: 0.03627273540201209, dphi_il: 0.06482443166669735, dphi_k_st: -0.16028964305010782, dphi_a_st: -0.011585997315185063, dphi_a_sw: 0.035350388540473475, bias: -0.4072987834001586}
      swing_ankle: {phi_a_sw: -0.04819177071082237, dphi_a_sw: 0.01987031546387667, bias: -0.04321113237543807}
      hip_adduction: {phi_a_st: 0.07245864520211119, dphi_a_st: 0.05889529905939808, phi_roll: -0.010593223300981655, phi_yaw: -0.08708056364164346, phi_add: 0.06257109894676606, dphi_roll: 0.28416239610466876, dphi_yaw: 0.056269400556327676, dphi_add: 0.07482810885930999, bias: 0.16840302427631565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9628108080426653, inter_leg: 1.132384021921344, stance_knee: 1.0029854379518253, swing_knee: 1.0567754491498653, stance_ankle: 0.9623866642511071, swing_ankle: 0.9702979517234374, hip_adduction: 1.0060345163187208}
    pd_gains:
      upper_body: {kp: 36.86177284658318, kd: 1.0847691979509393}
      inter_leg: {kp: 28.08172942764462, kd: 0.2604760867970605}
      stance_knee: {kp: 39.636670589556196, kd: 1.2622300588896695}
      swing_knee: {kp: 2.679658082356364, kd: 0.07473206002304919}
      stance_ankle: {kp: 34.42643579935857, kd: 0.42978926793976685}
      swing_ankle: {kp: 6.701870912414007, kd: 0.42370656998405204}
      hip_adduction: {kp: 15.569040702361958, kd: 1.0815928907206713}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.142186460627492, phi_a_st: 0.08376804829782995, dphi_b: -0.10898155974776924, dphi_k_st: 0.09585618869296504, dphi_k_sw: 0.08948363472346252, dphi_a_st: -0.07494802427138188, bias: -0.2491748078401144}
      inter_leg: {phi_t_st: 0.13403588622483092, phi_il: 0.08793026274516835, phi_k_st: 0.019943905012049262, phi_k_sw: -0.08670733379465907, phi_a_st: 0.02746924009258827, dphi_il: -0.2466619516768217, bias: 0.7447422962284366}
      stance_knee: {phi_k_st: -0.10800518515915174, dphi_k_st: 0.034731835542589226, bias: 0.11449604882719536}
      swing_knee: {phi_k_sw: 0.08772910794179888, dphi_k_sw: -0.051515892168080266, bias: -0.12309707797692081}
      stance_ankle: {phi_b: -0.019764463281811577, phi_k_st: -0.06608572232416195, phi_a_st: 0.17327626760045425, phi_a_sw: 0.12746533979132987, dphi_t_st: 0.05187917192667224, dphi_il: 0.05569788672879761, dphi_k_st: -0.16158678417829622, dphi_a_st: -0.02435109464664443, dphi_a_sw: 0.037928446068974005, bias: -0.3949905416291825}
      swing_ankle: {phi_a_sw: -0.04539931874888712, dphi_a_sw: 0.053145596421922715, bias: -0.030723587650459384}
      hip_adduction: {phi_a_st: 0.0668970237254271, dphi_a_st: 0.08107707715980007, phi_roll: -0.010439503467847432, phi_yaw: -0.09686666701518308, phi_add: 0.09980027694055477, dphi_roll: 0.25320818109883797, dphi_yaw: 0.05688815192495566, dphi_add: 0.04520107475969739, bias: 0.16043231052357027}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9677675245916043, inter_leg: 1.1424918344534547, stance_knee: 0.9963070148764209, swing_knee: 1.0785846927658456, stance_ankle: 0.9762301645782545, swing_ankle: 0.9903519195937489, hip_adduction: 1.0174907343360275}
    pd_gains:
      upper_body: {kp: 36.83667683728543, kd: 1.1062232371704062}
      inter_leg: {kp: 28.02505053475877, kd: 0.2997732921195401}
      stance_knee: {kp: 39.655354068601575, kd: 1.2577695357840004}
      swing_knee: {kp: 2.722839316076719, kd: 0.08685161684687841}
      stance_ankle: {kp: 34.448136839976, kd: 0.4357529607242927}
      swing_ankle: {kp: 6.6896894388386405, kd: 0.42026465345842146}
      hip_adduction: {kp: 15.622739896034137, kd: 1.0540606981186635}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13492897886130373, phi_a_st: 0.09337877050882763, dphi_b: -0.15435171743263837, dphi_k_st: 0.07724123547624144, dphi_k_sw: 0.07793774851353134, dphi_a_st: -0.07843419897559264, bias: -0.23497339735765088}
      inter_leg: {phi_t_st: 0.14858465255797004, phi_il: 0.08280428912621465, phi_k_st: 0.011494802202942692, phi_k_sw: -0.06034137834464154, phi_a_st: 0.02967867553393952, dphi_il: -0.2532216626972401, bias: 0.7001815439162871}
      stance_knee: {phi_k_st: -0.12854242095437277, dphi_k_st: 0.031198470835010747, bias: 0.08326008609884938}
      swing_knee: {phi_k_sw: 0.10269378014503598, dphi_k_sw: -0.06011163470123156, bias: -0.116532041284364}
      stance_ankle: {phi_b: -0.0059840319095888685, phi_k_st: -0.059574515946231255, phi_a_st: 0.17955505725020976, phi_a_sw: 0.1198007383692721, dphi_t_st: 0.03771977220008015, dphi_il: 0.06733548704315041, dphi_k_st: -0.15799925190566175, dphi_a_st: -0.010376780184443476, dphi_a_sw: 0.03552250827469168, bias: -0.4022973050011868}
      swing_ankle: {phi_a_sw: -0.04362191551361464, dphi_a_sw: 0.053597553536168574, bias: -0.005312548784000425}
      hip_adduction: {phi_a_st: 0.06687878085458737, dphi_a_st: 0.060753909953853845, phi_roll: -0.011875114643390436, phi_yaw: -0.06781483267778793, phi_add: 0.08946392607104368, dphi_roll: 0.2690781322310064, dphi_yaw: 0.0698497640658653, dphi_add: 0.01701549408125775, bias: 0.173345901988928}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1364312668205356, stance_knee: 0.9985679287003982, swing_knee: 1.0726540659894772, stance_ankle: 1.0177753426182787, swing_ankle: 0.9955464321575326, hip_adduction: 1.034907487806271}
    pd_gains:
      upper_body: {kp: 36.843343530629106, kd: 1.0961139663995365}
      inter_leg: {kp: 28.08756047922617, kd: 0.30003240986378676}
      stance_knee: {kp: 39.60621345160772, kd: 1.265526456122158}
      swing_knee: {kp: 2.717730608797594, kd: 0.086572119316323}
      stance_ankle: {kp: 34.43608815457262, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.4282479973440566}
      hip_adduction: {kp: 15.587649412024298, kd: 1.0548408896292172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1533397026227375, phi_a_st: 0.0930155567478926, dphi_b: -0.1549663579353683, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.08066132056225901, dphi_a_st: -0.06807478547305863, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.14137299062537179, phi_il: 0.0586388005829532, phi_k_st: 0.010963860555329084, phi_k_sw: -0.050527925888372086, phi_a_st: 0.031596062968955445, dphi_il: -0.26136736111297637, bias: 0.72516763124159}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.07588957630466156, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.02942446760004637, phi_k_st: -0.048696965550851797, phi_a_st: 0.17657058895186506, phi_a_sw: 0.14326541733871873, dphi_t_st: 0.03556471977598308, dphi_il: 0.07077483886176182, dphi_k_st: -0.1601301459819929, dphi_a_st: -0.005285236744934509, dphi_a_sw: 0.032483703932141526, bias: -0.40581764372691315}
      swing_ankle: {phi_a_sw: -0.043836382609297564, dphi_a_sw: 0.023949156760970786, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.07596518861358288, dphi_a_st: 0.04083071823899307, phi_roll: -0.03470309161143094, phi_yaw: -0.08431320521136652, phi_add: 0.09697092897552365, dphi_roll: 0.2633436926500421, dphi_yaw: 0.049764677326721816, dphi_add: 0.059632571537896466, bias: 0.16465159109288494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8953186518242533, inter_leg: 1.114842327826512, stance_knee: 0.9896255048237333, swing_knee: 1.0626855756261502, stance_ankle: 0.9991351194939481, swing_ankle: 0.9872022774287604, hip_adduction: 1.0220623837604572}
    pd_gains:
      upper_body: {kp: 36.846787311482196, kd: 1.0765026336561012}
      inter_leg: {kp: 28.06542949034499, kd: 0.2573847868184465}
      stance_knee: {kp: 39.61246956596289, kd: 1.2480131883844143}
      swing_knee: {kp: 2.684531417126583, kd: 0.0626004745413007}
      stance_ankle: {kp: 34.45169439858065, kd: 0.46967690560765685}
      swing_ankle: {kp: 6.687667574768839, kd: 0.44068210335184715}
      hip_adduction: {kp: 15.589898868163836, kd: 1.1043296337030613}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14313175854924626, phi_a_st: 0.09465364043809694, dphi_b: -0.10309992087774673, dphi_k_st: 0.07917917002792149, dphi_k_sw: 0.11262977883773798, dphi_a_st: -0.0646773070059217, bias: -0.2248951500034635}
      inter_leg: {phi_t_st: 0.17662354131434896, phi_il: 0.09179576308182254, phi_k_st: 0.007096108240218147, phi_k_sw: -0.05628747974664843, phi_a_st: 0.01216469182193261, dphi_il: -0.2826835997831583, bias: 0.7138928788498412}
      stance_knee: {phi_k_st: -0.1270559573955842, dphi_k_st: 0.01816304904298651, bias: 0.13011335786902423}
      swing_knee: {phi_k_sw: 0.08648849789225418, dphi_k_sw: -0.06209804805482391, bias: -0.10645564598305388}
      stance_ankle: {phi_b: -0.03488495229028465, phi_k_st: -0.0546919493913839, phi_a_st: 0.17436133835352383, phi_a_sw: 0.14168556961287823, dphi_t_st: 0.03945571220207882, dphi_il: 0.08184755597101744, dphi_k_st: -0.15577276713876698, dphi_a_st: -0.006915930314866413, dphi_a_sw: 0.07054529669037372, bias: -0.37994867769467866}
      swing_ankle: {phi_a_sw: -0.09942533613565331, dphi_a_sw: 0.06708860607403826, bias: -0.024489003748434025}
      hip_adduction: {phi_a_st: 0.03629518701820964, dphi_a_st: 0.08089360761969991, phi_roll: -0.0002950100992262137, phi_yaw: -0.05672351784967723, phi_add: 0.08952659098159377, dphi_roll: 0.2941834116333302, dphi_yaw: 0.047362293167346824, dphi_add: 0.019455385302690816, bias: 0.15406667047035197}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9378642029313453, inter_leg: 1.1208123254942983, stance_knee: 0.9788324864222581, swing_knee: 1.0434244572410165, stance_ankle: 0.9904173470105715, swing_ankle: 0.9876640087973194, hip_adduction: 0.9975482207983504}
    pd_gains:
      upper_body: {kp: 36.85077876372755, kd: 1.0869838997179222}
      inter_leg: {kp: 28.078273466639107, kd: 0.25715049876091234}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.423536304179656, kd: 0.467143579860821}
      swing_ankle: {kp: 6.682104815833047, kd: 0.44807669194874056}
      hip_adduction: {kp: 15.594062250858668, kd: 1.1068248866676735}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1268662204846663, phi_a_st: 0.08709647425578815, dphi_b: -0.13866191144270465, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.09982250226559347, dphi_a_st: -0.07875909258800423, bias: -0.22884394491435733}
      inter_leg: {phi_t_st: 0.14131976102928998, phi_il: 0.05015472818947939, phi_k_st: 0.017234456533168817, phi_k_sw: -0.04962659127575883, phi_a_st: 0.007952426030474587, dphi_il: -0.24835986828127482, bias: 0.7147809739726149}
      stance_knee: {phi_k_st: -0.10479704716636006, dphi_k_st: 0.046227326214748767, bias: 0.10893627156921705}
      swing_knee: {phi_k_sw: 0.09154153579715796, dphi_k_sw: -0.06836277751149358, bias: -0.10446853555956644}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.049173486981384684, phi_a_st: 0.1464267654856495, phi_a_sw: 0.13611431667321822, dphi_t_st: 0.05422837155495495, dphi_il: 0.06516600502329147, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.00958176771304964, dphi_a_sw: 0.04743852577716944, bias: -0.4137971960432615}
      swing_ankle: {phi_a_sw: -0.10055545867171482, dphi_a_sw: 0.04682080047818988, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.00795980745782095, dphi_a_st: 0.04780311378642316, phi_roll: -0.027571652981323757, phi_yaw: -0.053047059523409185, phi_add: 0.09695846599226032, dphi_roll: 0.2971627471141909, dphi_yaw: 0.06826211602406924, dphi_add: 0.03940684512975584, bias: 0.16505370679086687}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9602182831814451, inter_leg: 1.1193940176474524, stance_knee: 1.0070289539447443, swing_knee: 1.0770849405515686, stance_ankle: 0.9790919247592763, swing_ankle: 0.9775090905305176, hip_adduction: 0.9969740602031674}
    pd_gains:
      upper_body: {kp: 36.84952949576469, kd: 1.0973840561286095}
      inter_leg: {kp: 28.090368162401845, kd: 0.25275862505409197}
      stance_knee: {kp: 39.65076173785739, kd: 1.2826665242617885}
      swing_knee: {kp: 2.7188862898372355, kd: 0.08808596426895318}
      stance_ankle: {kp: 34.43540491497543, kd: 0.4682035988402971}
      swing_ankle: {kp: 6.692966808708903, kd: 0.4604311933527939}
      hip_adduction: {kp: 15.579110158285639, kd: 1.0505203064523017}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1547411516670978, phi_a_st: 0.09681306042171176, dphi_b: -0.1534453029254537, dphi_k_st: 0.06714348266479085, dphi_k_sw: 0.08075290752335336, dphi_a_st: -0.087398230629698, bias: -0.2474054609353395}
      inter_leg: {phi_t_st: 0.14735356051943918, phi_il: 0.05516084419365274, phi_k_st: 0.030258499973773563, phi_k_sw: -0.07687133560387885, phi_a_st: 0.0011335819456025215, dphi_il: -0.23627241396317122, bias: 0.7243788426659868}
      stance_knee: {phi_k_st: -0.10901032728349812, dphi_k_st: 0.041806485139376286, bias: 0.07744964153624721}
      swing_knee: {phi_k_sw: 0.08792133994049492, dphi_k_sw: -0.05110199691138628, bias: -0.07944818127045146}
      stance_ankle: {phi_b: -0.036534100029552666, phi_k_st: -0.039274752763173625, phi_a_st: 0.17923938844039874, phi_a_sw: 0.15312273591089165, dphi_t_st: 0.03325902132840316, dphi_il: 0.07259374630331643, dphi_k_st: -0.1625919987714906, dphi_a_st: -0.002881068516481142, dphi_a_sw: 0.0387345518966331, bias: -0.40636263457815547}
      swing_ankle: {phi_a_sw: -0.04223997577426362, dphi_a_sw: 0.06062247812978851, bias: -0.004719060537163188}
      hip_adduction: {phi_a_st: 0.00359543271816917, dphi_a_st: 0.04570335888353102, phi_roll: -0.028672194917978944, phi_yaw: -0.04747267416383749, phi_add: 0.048963949675515206, dphi_roll: 0.26162755125137593, dphi_yaw: 0.06112298349934948, dphi_add: 0.04960746494284659, bias: 0.17921771548423854}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380674029073031, inter_leg: 1.1347778677695126, stance_knee: 1.008843165524432, swing_knee: 1.053681041617771, stance_ankle: 1.0132984964353402, swing_ankle: 0.9877151900532457, hip_adduction: 0.9968409835913953}
    pd_gains:
      upper_body: {kp: 36.834496077058084, kd: 1.0995579255784385}
      inter_leg: {kp: 28.02259962820595, kd: 0.252857691861964}
      stance_knee: {kp: 39.62071308242502, kd: 1.2763211718583503}
      swing_knee: {kp: 2.693178515516316, kd: 0.08400282142153848}
      stance_ankle: {kp: 34.39528024525275, kd: 0.4448611587597458}
      swing_ankle: {kp: 6.662416563018971, kd: 0.4204910835374272}
      hip_adduction: {kp: 15.622296155814206, kd: 1.1081820999922953}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13329857568949133, phi_a_st: 0.06291020207317687, dphi_b: -0.14961722192661928, dphi_k_st: 0.05430092700040258, dphi_k_sw: 0.09793109207117993, dphi_a_st: -0.08785669191749478, bias: -0.22352103373324952}
      inter_leg: {phi_t_st: 0.1492143603274471, phi_il: 0.059579972362480485, phi_k_st: 0.024753485852815393, phi_k_sw: -0.06321913709979513, phi_a_st: 0.03710782887222395, dphi_il: -0.24330314947427872, bias: 0.7044486957671081}
      stance_knee: {phi_k_st: -0.12367009228469203, dphi_k_st: 0.02489290538600527, bias: 0.1201206457572307}
      swing_knee: {phi_k_sw: 0.08701665753090183, dphi_k_sw: -0.018646096993449744, bias: -0.0838495266160645}
      stance_ankle: {phi_b: -0.017882517341542413, phi_k_st: -0.06015237432220046, phi_a_st: 0.17335478587232947, phi_a_sw: 0.13108135119748218, dphi_t_st: 0.039823492279076486, dphi_il: 0.07405127005296652, dphi_k_st: -0.15340559456148653, dphi_a_st: -0.002927140686029315, dphi_a_sw: 0.03917071178646759, bias: -0.41013113539592433}
      swing_ankle: {phi_a_sw: -0.054510894094950205, dphi_a_sw: 0.02630248119633661, bias: -0.03268372395291053}
      hip_adduction: {phi_a_st: 0.06666979048725234, dphi_a_st: 0.06565782782245114, phi_roll: -0.010053164396886666, phi_yaw: -0.07527609933316093, phi_add: 0.06270952614098146, dphi_roll: 0.28732231721535967, dphi_yaw: 0.06604934409041234, dphi_add: 0.06404456280932314, bias: 0.17607471241109168}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304364197087993, inter_leg: 1.1426242213951048, stance_knee: 1.0084971959686901, swing_knee: 1.0329870944600223, stance_ankle: 1.0158177312420238, swing_ankle: 0.9873292366718532, hip_adduction: 0.9910411132549759}
    pd_gains:
      upper_body: {kp: 36.863606299823545, kd: 1.1049333391912382}
      inter_leg: {kp: 28.09787079917329, kd: 0.22711626747849165}
      stance_knee: {kp: 39.60445942397511, kd: 1.2768733440064064}
      swing_knee: {kp: 2.6735904882766897, kd: 0.08645282979267768}
      stance_ankle: {kp: 34.390250408145846, kd: 0.4499554330987206}
      swing_ankle: {kp: 6.690570402805901, kd: 0.45193083346470664}
      hip_adduction: {kp: 15.608934450904759, kd: 1.0891682543777446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13254925421981456, phi_a_st: 0.07096647073853593, dphi_b: -0.12270490190447261, dphi_k_st: 0.07106850771316801, dphi_k_sw: 0.0967694717601918, dphi_a_st: -0.09486935498515114, bias: -0.21294680639867228}
      inter_leg: {phi_t_st: 0.1391017161301306, phi_il: 0.06228926456415301, phi_k_st: 0.0416352718250084, phi_k_sw: -0.0499041236482223, phi_a_st: 0.013926572983670407, dphi_il: -0.24785518214746322, bias: 0.7046450199126444}
      stance_knee: {phi_k_st: -0.13100574233427523, dphi_k_st: 0.020408711543255034, bias: 0.13046609259443817}
      swing_knee: {phi_k_sw: 0.10145944419711492, dphi_k_sw: -0.010010133756435158, bias: -0.08278221336313434}
      stance_ankle: {phi_b: -0.012511653006845001, phi_k_st: -0.08017291145864941, phi_a_st: 0.17990968380468703, phi_a_sw: 0.14804680526043423, dphi_t_st: 0.018563934395043002, dphi_il: 0.08871878990485829, dphi_k_st: -0.18531892925454538, dphi_a_st: -0.008606465905670407, dphi_a_sw: 0.04960975099422709, bias: -0.3945356188988979}
      swing_ankle: {phi_a_sw: -0.04462715677756726, dphi_a_sw: 0.020024776412490338, bias: -0.041349992815315186}
      hip_adduction: {phi_a_st: 0.07441271413586746, dphi_a_st: 0.044440830400097366, phi_roll: -0.033527168105293596, phi_yaw: -0.09391793200861825, phi_add: 0.06905487279950806, dphi_roll: 0.28172201672755276, dphi_yaw: 0.07751295546656074, dphi_add: 0.06312355619407432, bias: 0.14844416201801405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9496915465126164, inter_leg: 1.1013077861607636, stance_knee: 1.0026133721241328, swing_knee: 1.0622360003107245, stance_ankle: 1.0042495699173735, swing_ankle: 0.9854743957283054, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.84564776226669, kd: 1.08650082399498}
      inter_leg: {kp: 28.070908663116263, kd: 0.24547809528850695}
      stance_knee: {kp: 39.63911788876336, kd: 1.2898154879555321}
      swing_knee: {kp: 2.6800281043223255, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.39262863074099, kd: 0.4683680889109539}
      swing_ankle: {kp: 6.683756370507493, kd: 0.42202157486001246}
      hip_adduction: {kp: 15.560240425514722, kd: 1.1108104282348168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15642454861559277, phi_a_st: 0.08889479298125477, dphi_b: -0.14443711524304317, dphi_k_st: 0.06437765750586309, dphi_k_sw: 0.1094680047291636, dphi_a_st: -0.09127550497020734, bias: -0.22464487273267}
      inter_leg: {phi_t_st: 0.17624979380873412, phi_il: 0.05029125633180029, phi_k_st: 0.028350451626783412, phi_k_sw: -0.06920444568036264, phi_a_st: 0.018832589654494164, dphi_il: -0.24291304316825377, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13202123887404432, dphi_k_st: 0.07181198190675213, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.08710521820573111, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.016835807195213878, phi_k_st: -0.059345220493866375, phi_a_st: 0.1633115566436508, phi_a_sw: 0.12520914157347715, dphi_t_st: 0.020188642062123646, dphi_il: 0.056455443612224036, dphi_k_st: -0.17109465129852267, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.04391936175343184, bias: -0.40454151814068257}
      swing_ankle: {phi_a_sw: -0.06312177395282101, dphi_a_sw: 0.02278500456446923, bias: -0.04880342263664622}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.06399504855109715, phi_roll: -0.0007121917062652932, phi_yaw: -0.09195845393660053, phi_add: 0.10591944813218492, dphi_roll: 0.3160889035998861, dphi_yaw: 0.06972399661707372, dphi_add: 0.04910163404177328, bias: 0.16408215223509967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9369678098818167, inter_leg: 1.1298370935758284, stance_knee: 1.0019857807458235, swing_knee: 1.0329532463175795, stance_ankle: 1.0086597561760244, swing_ankle: 0.9654205434415253, hip_adduction: 0.9849359990368564}
    pd_gains:
      upper_body: {kp: 36.849085888250166, kd: 1.0710188847543773}
      inter_leg: {kp: 28.088243319736655, kd: 0.2508471027762738}
      stance_knee: {kp: 39.61117747800552, kd: 1.290157243836706}
      swing_knee: {kp: 2.693028028227662, kd: 0.09872724751338048}
      stance_ankle: {kp: 34.39112059105357, kd: 0.44861945421910826}
      swing_ankle: {kp: 6.661786033546875, kd: 0.44235890679721224}
      hip_adduction: {kp: 15.61533612509736, kd: 1.09866334628002}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13357029941937704, phi_a_st: 0.06850472894802208, dphi_b: -0.1276526855114216, dphi_k_st: 0.047682360449923876, dphi_k_sw: 0.10200246563122835, dphi_a_st: -0.10077260056600064, bias: -0.2142869474819915}
      inter_leg: {phi_t_st: 0.1474243747461718, phi_il: 0.054555945707290644, phi_k_st: 0.044986090065191234, phi_k_sw: -0.053914118654616976, phi_a_st: 0.01674437187559221, dphi_il: -0.2530353363317656, bias: 0.706711468528148}
      stance_knee: {phi_k_st: -0.14644989293776225, dphi_k_st: 0.026335403011472476, bias: 0.1312780491728307}
      swing_knee: {phi_k_sw: 0.10132812231887432, dphi_k_sw: -0.023531294615465877, bias: -0.07512381042910114}
      stance_ankle: {phi_b: -0.022667524337540285, phi_k_st: -0.06631870370667191, phi_a_st: 0.16946396045470127, phi_a_sw: 0.14410590904016607, dphi_t_st: 0.04755365037283144, dphi_il: 0.06680799763036945, dphi_k_st: -0.18054999028114313, dphi_a_st: 0.01467913288936086, dphi_a_sw: 0.03831398547897773, bias: -0.4011431772415607}
      swing_ankle: {phi_a_sw: -0.04431976549579962, dphi_a_sw: 0.03326365059737162, bias: -0.02409780479711403}
      hip_adduction: {phi_a_st: 0.0678875946331896, dphi_a_st: 0.052191888824097595, phi_roll: -0.031132453237986312, phi_yaw: -0.08790292291985859, phi_add: 0.05611975563371325, dphi_roll: 0.2765290549848801, dphi_yaw: 0.05613568858196756, dphi_add: 0.06959359618717939, bias: 0.15387185925888608}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9533958990428315, inter_leg: 1.1574628629546377, stance_knee: 1.0052453901437879, swing_knee: 1.0507650155541284, stance_ankle: 1.0021436496434928, swing_ankle: 0.982806627724468, hip_adduction: 1.0202345343250978}
    pd_gains:
      upper_body: {kp: 36.84472365824702, kd: 1.0887152429198084}
      inter_leg: {kp: 28.07761661074349, kd: 0.24250822760704452}
      stance_knee: {kp: 39.606003297041454, kd: 1.2869279229531863}
      swing_knee: {kp: 2.681110584767628, kd: 0.08325963614020174}
      stance_ankle: {kp: 34.45832366787284, kd: 0.46884211972490725}
      swing_ankle: {kp: 6.679525390225678, kd: 0.41862922686787957}
      hip_adduction: {kp: 15.554079411916764, kd: 1.1150838462963069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1566937746752655, phi_a_st: 0.10203210942010205, dphi_b: -0.1165230453043796, dphi_k_st: 0.0807164930152693, dphi_k_sw: 0.10562190660120394, dphi_a_st: -0.08154939331270784, bias: -0.2202601197376329}
      inter_leg: {phi_t_st: 0.17009244077406738, phi_il: 0.06623496282850398, phi_k_st: 0.0295420340971013, phi_k_sw: -0.07897641705204908, phi_a_st: 0.013043339218161483, dphi_il: -0.22676181826414224, bias: 0.7214875856112651}
      stance_knee: {phi_k_st: -0.13539728124343203, dphi_k_st: 0.0732538929544012, bias: 0.12340843025037951}
      swing_knee: {phi_k_sw: 0.09124717818337591, dphi_k_sw: -0.06554821072524095, bias: -0.07698948519961837}
      stance_ankle: {phi_b: -0.006040217770956188, phi_k_st: -0.06335878651600105, phi_a_st: 0.16061364587302218, phi_a_sw: 0.15366482122681355, dphi_t_st: 0.022797130058737746, dphi_il: 0.059757259966010196, dphi_k_st: -0.17417801007620898, dphi_a_st: 0.0038245802484083674, dphi_a_sw: 0.04248167836145378, bias: -0.4020913710004948}
      swing_ankle: {phi_a_sw: -0.04951809941606447, dphi_a_sw: 0.03356130684737349, bias: -0.04852985121595506}
      hip_adduction: {phi_a_st: 0.07030016767420517, dphi_a_st: 0.06414210538399043, phi_roll: -0.03249828505453203, phi_yaw: -0.07897301591171225, phi_add: 0.10226949011455794, dphi_roll: 0.307151229631455, dphi_yaw: 0.0663491826720975, dphi_add: 0.044270148361835245, bias: 0.16452179112864568}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9199612096201595, inter_leg: 1.1425610722642328, stance_knee: 0.9947927595279515, swing_knee: 1.0509070013988258, stance_ankle: 0.9548726003422016, swing_ankle: 0.9797531899268213, hip_adduction: 1.011461469877779}
    pd_gains:
      upper_body: {kp: 36.855875657344235, kd: 1.0706640964595902}
      inter_leg: {kp: 28.024080615484227, kd: 0.24080635650952764}
      stance_knee: {kp: 39.64598920975176, kd: 1.2729462392847233}
      swing_knee: {kp: 2.6853210596978734, kd: 0.07231840025546535}
      stance_ankle: {kp: 34.41684372671783, kd: 0.4378556799175382}
      swing_ankle: {kp: 6.65826491047008, kd: 0.44102887842399935}
      hip_adduction: {kp: 15.609466583704526, kd: 1.09434827250434}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13298539104126067, phi_a_st: 0.0779068607162241, dphi_b: -0.11685022733879499, dphi_k_st: 0.09743797699360641, dphi_k_sw: 0.1072148245410721, dphi_a_st: -0.06620125895234029, bias: -0.2436534154615856}
      inter_leg: {phi_t_st: 0.16633274899323805, phi_il: 0.06594234162718401, phi_k_st: 0.012302665062478116, phi_k_sw: -0.03051367044506409, phi_a_st: 0.03057054257407148, dphi_il: -0.2651908375677296, bias: 0.7391854674845225}
      stance_knee: {phi_k_st: -0.1363265734992393, dphi_k_st: 0.008888918219197918, bias: 0.13105418404448554}
      swing_knee: {phi_k_sw: 0.08795988918492795, dphi_k_sw: -0.020552912610440344, bias: -0.11984610591266129}
      stance_ankle: {phi_b: -0.014076611753661728, phi_k_st: -0.060686546276180996, phi_a_st: 0.16124549595224186, phi_a_sw: 0.14615792711522063, dphi_t_st: 0.04597778120922734, dphi_il: 0.06690597521169087, dphi_k_st: -0.1594552844950318, dphi_a_st: 0.019962462056324935, dphi_a_sw: 0.034734648028591886, bias: -0.39944489031342645}
      swing_ankle: {phi_a_sw: -0.1012704047312199, dphi_a_sw: 0.028564994101167706, bias: -0.0378721980718337}
      hip_adduction: {phi_a_st: 0.06919794091690587, dphi_a_st: 0.049045715868360325, phi_roll: -0.010864834807145505, phi_yaw: -0.08365147106042192, phi_add: 0.04629664582895571, dphi_roll: 0.29769652080459585, dphi_yaw: 0.06167587693820307, dphi_add: 0.04365606916109244, bias: 0.15234270494356836}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9317497143444634, inter_leg: 1.1034424974644534, stance_knee: 0.9914297336715756, swing_knee: 1.0632767463292991, stance_ankle: 0.9913463497390287, swing_ankle: 0.9781651282118187, hip_adduction: 1.0036217141118202}
    pd_gains:
      upper_body: {kp: 36.85969527325915, kd: 1.0648302205169407}
      inter_leg: {kp: 28.08149189815, kd: 0.23107732874735606}
      stance_knee: {kp: 39.59122612845118, kd: 1.2719432753096418}
      swing_knee: {kp: 2.6804494334486537, kd: 0.05277479983790617}
      stance_ankle: {kp: 34.390300412305635, kd: 0.4530880288188672}
      swing_ankle: {kp: 6.671923642506941, kd: 0.4486140170679348}
      hip_adduction: {kp: 15.586149598570147, kd: 1.1048982657783424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12396266470912366, phi_a_st: 0.07131471881210374, dphi_b: -0.14614836052434022, dphi_k_st: 0.08328794104648177, dphi_k_sw: 0.10912624782050899, dphi_a_st: -0.09535549756673169, bias: -0.21620193593795894}
      inter_leg: {phi_t_st: 0.14725593181908403, phi_il: 0.060170043461375555, phi_k_st: 0.03654325077222819, phi_k_sw: -0.0729831461326406, phi_a_st: -0.004170120369473144, dphi_il: -0.24461383694237704, bias: 0.7252560719550619}
      stance_knee: {phi_k_st: -0.12278757582670874, dphi_k_st: 0.02976748587223975, bias: 0.11277289668767017}
      swing_knee: {phi_k_sw: 0.09113807269697749, dphi_k_sw: -0.07251464993270754, bias: -0.1343653714366962}
      stance_ankle: {phi_b: -0.02985175625973616, phi_k_st: -0.07087271816742509, phi_a_st: 0.197491514463039, phi_a_sw: 0.10276781843026762, dphi_t_st: 0.03169999032165537, dphi_il: 0.0538682329625828, dphi_k_st: -0.16384363297317764, dphi_a_st: 0.0015436138863906658, dphi_a_sw: 0.0571308196515382, bias: -0.4091992721152053}
      swing_ankle: {phi_a_sw: -0.03992497743031497, dphi_a_sw: 0.048209661856418194, bias: -0.029663381690952666}
      hip_adduction: {phi_a_st: 0.07032678822235269, dphi_a_st: 0.12671472553405005, phi_roll: -0.0010312579054128751, phi_yaw: -0.0918232494421929, phi_add: 0.10653037403213216, dphi_roll: 0.27423902686235796, dphi_yaw: 0.0753477736228275, dphi_add: 0.056623886990263606, bias: 0.18091744895625692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200252009484189, inter_leg: 1.1380642498709326, stance_knee: 1.0412357384039446, swing_knee: 1.0453887978807537, stance_ankle: 1.0235280753933425, swing_ankle: 0.9959196008550976, hip_adduction: 1.0367683141632966}
    pd_gains:
      upper_body: {kp: 36.836367741035346, kd: 1.1008616527064834}
      inter_leg: {kp: 28.065114716619487, kd: 0.2644221296824632}
      stance_knee: {kp: 39.59911152696664, kd: 1.2629064119289672}
      swing_knee: {kp: 2.6841248560398703, kd: 0.08906401267561478}
      stance_ankle: {kp: 34.440505840024464, kd: 0.43921110854768536}
      swing_ankle: {kp: 6.693234158186461, kd: 0.42901401718215576}
      hip_adduction: {kp: 15.590893800302466, kd: 1.124781094055197}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13489745332524689, phi_a_st: 0.06376209457735041, dphi_b: -0.12644738420043666, dphi_k_st: 0.055951183923799865, dphi_k_sw: 0.10616935018393459, dphi_a_st: -0.07051273025037297, bias: -0.21063161416556553}
      inter_leg: {phi_t_st: 0.1323046897842224, phi_il: 0.05627199745203783, phi_k_st: 0.016811559975817066, phi_k_sw: -0.04534206864798996, phi_a_st: 0.014281908665310998, dphi_il: -0.22649378652240282, bias: 0.7312725169068304}
      stance_knee: {phi_k_st: -0.1376138919702276, dphi_k_st: 0.07848554449913511, bias: 0.11678360800527769}
      swing_knee: {phi_k_sw: 0.08913969234097595, dphi_k_sw: -0.07537987478038609, bias: -0.132716552961351}
      stance_ankle: {phi_b: -0.0225514649122273, phi_k_st: -0.0469547339949289, phi_a_st: 0.170474646666593, phi_a_sw: 0.14075308557806301, dphi_t_st: 0.026514296394702836, dphi_il: 0.07875094651561299, dphi_k_st: -0.1622880250192457, dphi_a_st: -0.005803195017265592, dphi_a_sw: 0.06778567637627543, bias: -0.4083549459682206}
      swing_ankle: {phi_a_sw: -0.05531418366137651, dphi_a_sw: 0.026919029760210322, bias: -0.014091116009178175}
      hip_adduction: {phi_a_st: 0.07969746420448989, dphi_a_st: 0.054080691451293995, phi_roll: -0.038337981827805165, phi_yaw: -0.09863135681028846, phi_add: 0.035840972411258776, dphi_roll: 0.30446806959252776, dphi_yaw: 0.06078786766821277, dphi_add: 0.05899940685415303, bias: 0.1727312143133207}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373986034993318, inter_leg: 1.1245641857885682, stance_knee: 0.9866571433006821, swing_knee: 1.0530322463216717, stance_ankle: 0.9623349179975769, swing_ankle: 0.9571967987460355, hip_adduction: 1.0232401109485847}
    pd_gains:
      upper_body: {kp: 36.83142206774027, kd: 1.0762160024564014}
      inter_leg: {kp: 28.02646662345271, kd: 0.25170018881025025}
      stance_knee: {kp: 39.605937563407686, kd: 1.2907683137554513}
      swing_knee: {kp: 2.6817161511532612, kd: 0.08942210088164053}
      stance_ankle: {kp: 34.431105892721526, kd: 0.4479774590809252}
      swing_ankle: {kp: 6.6831806890487515, kd: 0.4464790760524594}
      hip_adduction: {kp: 15.556463514137677, kd: 1.114225600088892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14234297360300144, phi_a_st: 0.09102228557286146, dphi_b: -0.12330762452656295, dphi_k_st: 0.05888796351342757, dphi_k_sw: 0.09918880433786421, dphi_a_st: -0.08521231115709496, bias: -0.2221700916774734}
      inter_leg: {phi_t_st: 0.16717108471934822, phi_il: 0.07662152923349815, phi_k_st: 0.011639921240239322, phi_k_sw: -0.06361062855024889, phi_a_st: -0.0006152360392989629, dphi_il: -0.23784110504996925, bias: 0.7112487421682434}
      stance_knee: {phi_k_st: -0.1293553062583711, dphi_k_st: 0.05958294566744688, bias: 0.13652245329325072}
      swing_knee: {phi_k_sw: 0.11144180565135427, dphi_k_sw: -0.02115139224805854, bias: -0.07717795576421112}
      stance_ankle: {phi_b: -0.022775242499044803, phi_k_st: -0.06306326140919602, phi_a_st: 0.1915178887845094, phi_a_sw: 0.14617273274590606, dphi_t_st: 0.04738172851312282, dphi_il: 0.08121952195298023, dphi_k_st: -0.15335821954458106, dphi_a_st: -0.0022822406016227577, dphi_a_sw: 0.05410340069581652, bias: -0.4177385448695859}
      swing_ankle: {phi_a_sw: -0.057331894037922194, dphi_a_sw: 0.02228608187163447, bias: -0.018850381225192794}
      hip_adduction: {phi_a_st: 0.07256813514680728, dphi_a_st: 0.0541135765972491, phi_roll: -0.018159927290073864, phi_yaw: -0.09641962392514127, phi_add: 0.06458077259372809, dphi_roll: 0.31518892169178525, dphi_yaw: 0.0589995327211202, dphi_add: 0.047628116201913796, bias: 0.14235996377753493}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9621421889736225, inter_leg: 1.1241479442012436, stance_knee: 1.0071816525934691, swing_knee: 1.0559840428628275, stance_ankle: 0.9673988518765141, swing_ankle: 0.9667818789309818, hip_adduction: 1.0085467949458848}
    pd_gains:
      upper_body: {kp: 36.8532889411344, kd: 1.0664064676507514}
      inter_leg: {kp: 28.08314505023822, kd: 0.2601273000138993}
      stance_knee: {kp: 39.66035591055358, kd: 1.2694605211451817}
      swing_knee: {kp: 2.6968365747571204, kd: 0.07681101799090284}
      stance_ankle: {kp: 34.390451208960265, kd: 0.4139356671554361}
      swing_ankle: {kp: 6.704064716278086, kd: 0.43126764410935825}
      hip_adduction: {kp: 15.564312965275171, kd: 1.0744210813581283}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1454273002814688, phi_a_st: 0.09000690277160561, dphi_b: -0.14605452608027297, dphi_k_st: 0.0796864185285549, dphi_k_sw: 0.08488253351052567, dphi_a_st: -0.05711908527027324, bias: -0.23781625072022172}
      inter_leg: {phi_t_st: 0.14490676825068652, phi_il: 0.07842696798894364, phi_k_st: 0.014310089922631478, phi_k_sw: -0.06867352254464848, phi_a_st: 0.013973525305369106, dphi_il: -0.247665351731796, bias: 0.7340094711533046}
      stance_knee: {phi_k_st: -0.1293956412867203, dphi_k_st: 0.028016469484106802, bias: 0.11102370637713883}
      swing_knee: {phi_k_sw: 0.08535932427903628, dphi_k_sw: -0.04639745754081755, bias: -0.09673214627444636}
      stance_ankle: {phi_b: -0.03626014445018172, phi_k_st: -0.04902097076308595, phi_a_st: 0.19045266341028247, phi_a_sw: 0.1322227000598431, dphi_t_st: 0.043846822218410686, dphi_il: 0.05640851602439276, dphi_k_st: -0.12089622974706171, dphi_a_st: -0.016643676869853647, dphi_a_sw: 0.03760027579630874, bias: -0.41661593523551377}
      swing_ankle: {phi_a_sw: -0.037335147702756456, dphi_a_sw: 0.033577824944639484, bias: -0.010265889727531547}
      hip_adduction: {phi_a_st: 0.06139150734424192, dphi_a_st: 0.03278354912566816, phi_roll: -0.02653612365414588, phi_yaw: -0.0860310066285622, phi_add: 0.11194640071452122, dphi_roll: 0.2516043648366157, dphi_yaw: 0.057173569256229274, dphi_add: 0.05757318902481762, bias: 0.17589288314691762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.937919349227701, inter_leg: 1.12673875287208, stance_knee: 1.0127669192744888, swing_knee: 1.0551008610667387, stance_ankle: 1.011665926551315, swing_ankle: 0.9872291404314099, hip_adduction: 0.9883973976142216}
    pd_gains:
      upper_body: {kp: 36.83532706683865, kd: 1.1137119183058957}
      inter_leg: {kp: 28.010841348558714, kd: 0.25758186535997607}
      stance_knee: {kp: 39.622784428576125, kd: 1.2749611264658176}
      swing_knee: {kp: 2.6842198135892317, kd: 0.07992470485994116}
      stance_ankle: {kp: 34.39035882974844, kd: 0.44308647036111076}
      swing_ankle: {kp: 6.681142794785155, kd: 0.41581070032259093}
      hip_adduction: {kp: 15.622725542058026, kd: 1.1127029799815178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12875402709142847, phi_a_st: 0.05382559266462213, dphi_b: -0.14831984726313174, dphi_k_st: 0.04844314334677189, dphi_k_sw: 0.10796905326830752, dphi_a_st: -0.09729779847210934, bias: -0.23059527795621707}
      inter_leg: {phi_t_st: 0.16399656644577235, phi_il: 0.06057581434357923, phi_k_st: 0.024141796024754195, phi_k_sw: -0.07869781221144417, phi_a_st: 0.0309928704132113, dphi_il: -0.2579141767481362, bias: 0.7108549245036516}
      stance_knee: {phi_k_st: -0.13602927727946135, dphi_k_st: 0.025343120694073514, bias: 0.12175132265998823}
      swing_knee: {phi_k_sw: 0.0932471513546454, dphi_k_sw: -0.03512750814277881, bias: -0.08969105347684893}
      stance_ankle: {phi_b: -0.023680028072340854, phi_k_st: -0.06366870976993932, phi_a_st: 0.1708708044002248, phi_a_sw: 0.13544472511971467, dphi_t_st: 0.04353618999479998, dphi_il: 0.07314548903231602, dphi_k_st: -0.160865213629036, dphi_a_st: -0.006330179654290049, dphi_a_sw: 0.03523656521278717, bias: -0.40168440210232675}
      swing_ankle: {phi_a_sw: -0.04980252678987746, dphi_a_sw: 0.02489792477981498, bias: -0.031233965817246852}
      hip_adduction: {phi_a_st: 0.08092651467747763, dphi_a_st: 0.06374975639504593, phi_roll: -0.014128174843461096, phi_yaw: -0.07035042929815065, phi_add: 0.07489639381220897, dphi_roll: 0.2761391053958193, dphi_yaw: 0.0720134184768596, dphi_add: 0.06745817185898795, bias: 0.17082036230864905}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9273908754419683, inter_leg: 1.1503775308829254, stance_knee: 0.9859795195507188, swing_knee: 1.0498181435818885, stance_ankle: 1.0191089371381319, swing_ankle: 0.9777917872374247, hip_adduction: 1.0287214492321932}
    pd_gains:
      upper_body: {kp: 36.8444909016714, kd: 1.094878704606707}
      inter_leg: {kp: 28.064047238003756, kd: 0.25942621923753906}
      stance_knee: {kp: 39.63520701835968, kd: 1.2685138795274493}
      swing_knee: {kp: 2.6964732591096285, kd: 0.06816410729158817}
      stance_ankle: {kp: 34.438030789623575, kd: 0.4441274271300818}
      swing_ankle: {kp: 6.677701720092242, kd: 0.43283457697778155}
      hip_adduction: {kp: 15.585928357907779, kd: 1.1107167700791636}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12880677823163594, phi_a_st: 0.06657816620745101, dphi_b: -0.10631897286732606, dphi_k_st: 0.04317435784758391, dphi_k_sw: 0.09923347838661362, dphi_a_st: -0.07725090082587642, bias: -0.21988883693485467}
      inter_leg: {phi_t_st: 0.146465491527945, phi_il: 0.07725403614024653, phi_k_st: 0.029669808077736996, phi_k_sw: -0.04506257236496051, phi_a_st: 0.014884673038604941, dphi_il: -0.23467179334831145, bias: 0.7231194678613716}
      stance_knee: {phi_k_st: -0.14779419414009676, dphi_k_st: 0.06886396362493098, bias: 0.1255922159934679}
      swing_knee: {phi_k_sw: 0.08414415973342607, dphi_k_sw: -0.07741862593456876, bias: -0.12757539010909327}
      stance_ankle: {phi_b: -0.018012610917146156, phi_k_st: -0.06230294487534198, phi_a_st: 0.16562833317738096, phi_a_sw: 0.14409278748421095, dphi_t_st: 0.028162330441674165, dphi_il: 0.07094342708779619, dphi_k_st: -0.17153499664266225, dphi_a_st: 0.002792636168708734, dphi_a_sw: 0.056860984971358386, bias: -0.40992600012020725}
      swing_ankle: {phi_a_sw: -0.05107570668377738, dphi_a_sw: 0.0379638452518832, bias: -0.01877952953887093}
      hip_adduction: {phi_a_st: 0.07718418692988795, dphi_a_st: 0.06558617016369078, phi_roll: -0.026881567199341372, phi_yaw: -0.09577645013431407, phi_add: 0.10852289164466225, dphi_roll: 0.2968696840726697, dphi_yaw: 0.05429776679774554, dphi_add: 0.0568494863139566, bias: 0.1673674816600532}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9205292793510115, inter_leg: 1.1040712361085219, stance_knee: 1.0026133721241328, swing_knee: 1.0701080499643798, stance_ankle: 0.9769026770258628, swing_ankle: 0.9838793170949363, hip_adduction: 0.9985451714718834}
    pd_gains:
      upper_body: {kp: 36.84907779375445, kd: 1.0717806353509962}
      inter_leg: {kp: 28.070908663116263, kd: 0.2588708976516259}
      stance_knee: {kp: 39.63911788876336, kd: 1.295040256946789}
      swing_knee: {kp: 2.6842352918166252, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.39262863074099, kd: 0.4237316338942444}
      swing_ankle: {kp: 6.707187718468061, kd: 0.42180446437882074}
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
      upper_body: {phi_b: 0.14982201960946162, phi_a_st: 0.08889479298125477, dphi_b: -0.14443711524304317, dphi_k_st: 0.0741931040596444, dphi_k_sw: 0.10693364749423746, dphi_a_st: -0.06083528847019073, bias: -0.24132902193167427}
      inter_leg: {phi_t_st: 0.14343540557657133, phi_il: 0.06601612263308373, phi_k_st: 0.033679363002554856, phi_k_sw: -0.07544521124631309, phi_a_st: 0.007816777204442057, dphi_il: -0.24291304316825377, bias: 0.7149073246515973}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.03867109710995513, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.08710521820573111, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.016835807195213878, phi_k_st: -0.059345220493866375, phi_a_st: 0.14244862074536793, phi_a_sw: 0.13434161839288095, dphi_t_st: 0.041857028846789, dphi_il: 0.06562673928048546, dphi_k_st: -0.16204094029789148, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.030424867663775258, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.06312177395282101, dphi_a_sw: 0.0408799475795161, bias: -0.025474087766691626}
      hip_adduction: {phi_a_st: 0.06514056473679605, dphi_a_st: 0.12223256812915029, phi_roll: -0.0337457490788104, phi_yaw: -0.09195845393660053, phi_add: 0.05630244727349569, dphi_roll: 0.3160889035998861, dphi_yaw: 0.056122798916058994, dphi_add: 0.04192568129513558, bias: 0.19190501503165316}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9168481740635139, inter_leg: 1.1344634824761093, stance_knee: 0.9840559722596448, swing_knee: 1.0445492950972117, stance_ankle: 0.9935454380986938, swing_ankle: 0.9816801771650577, hip_adduction: 1.0160485475590328}
    pd_gains:
      upper_body: {kp: 36.838568653222985, kd: 1.0742343106155183}
      inter_leg: {kp: 28.082523940667897, kd: 0.24730341837272898}
      stance_knee: {kp: 39.630870892280726, kd: 1.2675490423500317}
      swing_knee: {kp: 2.697228939977634, kd: 0.07895862487729814}
      stance_ankle: {kp: 34.427190672146885, kd: 0.4343766845963265}
      swing_ankle: {kp: 6.68607232199654, kd: 0.43170759141797127}
      hip_adduction: {kp: 15.563056541081526, kd: 1.1077272076161424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12946897049109835, phi_a_st: 0.07377289014438312, dphi_b: -0.13968488465687598, dphi_k_st: 0.06508289638475866, dphi_k_sw: 0.10100889556300886, dphi_a_st: -0.07702081244961625, bias: -0.21807562364266644}
      inter_leg: {phi_t_st: 0.1383288297214199, phi_il: 0.05799901151830853, phi_k_st: 0.0096335958956033, phi_k_sw: -0.077003019555696, phi_a_st: 0.018015088455318542, dphi_il: -0.2853767574285768, bias: 0.7077907894086203}
      stance_knee: {phi_k_st: -0.1289551585743824, dphi_k_st: -0.0014296843942807895, bias: 0.11560227007088412}
      swing_knee: {phi_k_sw: 0.09643500344854908, dphi_k_sw: -0.07517672762573889, bias: -0.11285726715762406}
      stance_ankle: {phi_b: -0.036617621888160194, phi_k_st: -0.0689783722756554, phi_a_st: 0.16298130212536005, phi_a_sw: 0.11770150333933048, dphi_t_st: 0.047402260656166116, dphi_il: 0.06576215995879192, dphi_k_st: -0.18751449189990124, dphi_a_st: -0.002091727123102374, dphi_a_sw: 0.038487201254004885, bias: -0.4087228854603566}
      swing_ankle: {phi_a_sw: -0.052645012656756245, dphi_a_sw: 0.06097380266297091, bias: -0.019043453893737454}
      hip_adduction: {phi_a_st: 0.06446573242126294, dphi_a_st: 0.04026227619538785, phi_roll: -0.04244804731996106, phi_yaw: -0.08149014826086562, phi_add: 0.11506323903056598, dphi_roll: 0.29426690324722693, dphi_yaw: 0.060498824127955854, dphi_add: 0.028173482841237812, bias: 0.18026849201088896}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.909479803183765, inter_leg: 1.131114119072725, stance_knee: 1.0411355237282942, swing_knee: 1.0443938705128049, stance_ankle: 1.0216841954491958, swing_ankle: 0.981595665732929, hip_adduction: 1.0390440732592736}
    pd_gains:
      upper_body: {kp: 36.84629919036281, kd: 1.0661246785561984}
      inter_leg: {kp: 28.064559841655143, kd: 0.2582737233142989}
      stance_knee: {kp: 39.60764115633364, kd: 1.264898251042537}
      swing_knee: {kp: 2.687103378787092, kd: 0.09306075658196057}
      stance_ankle: {kp: 34.423521187895965, kd: 0.44486902604457174}
      swing_ankle: {kp: 6.699314857818211, kd: 0.44307215816928364}
      hip_adduction: {kp: 15.583584905229122, kd: 1.1110657721022628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14049038143293385, phi_a_st: 0.06641943952066628, dphi_b: -0.135925810562292, dphi_k_st: 0.08574257275741129, dphi_k_sw: 0.10341911031088719, dphi_a_st: -0.07520813707697586, bias: -0.21086390829087312}
      inter_leg: {phi_t_st: 0.132840158554207, phi_il: 0.052275923665010104, phi_k_st: 0.01704038207701659, phi_k_sw: -0.06111747590770174, phi_a_st: 0.012539397406885956, dphi_il: -0.2654036704254677, bias: 0.7075695415816826}
      stance_knee: {phi_k_st: -0.14706640768069856, dphi_k_st: 0.008699547699109241, bias: 0.10285452950014239}
      swing_knee: {phi_k_sw: 0.08660238469756742, dphi_k_sw: -0.06947901640210428, bias: -0.1367400146291495}
      stance_ankle: {phi_b: -0.013443338782891211, phi_k_st: -0.05121189383979566, phi_a_st: 0.18037263574093765, phi_a_sw: 0.15275170360663493, dphi_t_st: 0.05243121858141725, dphi_il: 0.08053808833877608, dphi_k_st: -0.18406030010442334, dphi_a_st: -0.016850882970561913, dphi_a_sw: 0.06974963596031844, bias: -0.40988718382565426}
      swing_ankle: {phi_a_sw: -0.04859256897042153, dphi_a_sw: 0.026447349134314707, bias: -0.02629443131876665}
      hip_adduction: {phi_a_st: 0.06934743252885639, dphi_a_st: 0.049372188896145315, phi_roll: -0.03347265861304958, phi_yaw: -0.08729052641416357, phi_add: 0.037321647541600396, dphi_roll: 0.30174438551043453, dphi_yaw: 0.04995598577699121, dphi_add: 0.041729208552786334, bias: 0.17049241141387128}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9302138136040554, inter_leg: 1.1347068274771897, stance_knee: 1.0034386899378813, swing_knee: 1.0195497547568397, stance_ankle: 0.993223741085394, swing_ankle: 0.9873992356552064, hip_adduction: 0.9899831303120675}
    pd_gains:
      upper_body: {kp: 36.86058913803763, kd: 1.080326475651708}
      inter_leg: {kp: 28.08595141430641, kd: 0.2380647461235175}
      stance_knee: {kp: 39.63967143401343, kd: 1.287566431489585}
      swing_knee: {kp: 2.6751705268497563, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.67425712988213, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.583512997650109, kd: 1.0937733150127016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12900905216554956, phi_a_st: 0.07605617601890291, dphi_b: -0.11585754170661933, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10882760859119632, dphi_a_st: -0.09160048985834904, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.08298842581521203, phi_k_st: 0.03377995803108643, phi_k_sw: -0.0773882332724935, phi_a_st: 0.02447047467562471, dphi_il: -0.2781545637176954, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.0944572348467697, dphi_k_sw: -0.007877205612189964, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.052694740120972, phi_a_st: 0.15040142997037922, phi_a_sw: 0.11225680340284923, dphi_t_st: 0.024536503007935032, dphi_il: 0.07469269330483072, dphi_k_st: -0.18192118664080859, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04391936175343184, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.050512215399664405, dphi_a_sw: 0.05653452338371641, bias: -0.03627169304533335}
      hip_adduction: {phi_a_st: 0.06843279773382585, dphi_a_st: 0.06504661747842035, phi_roll: -0.015875991441306612, phi_yaw: -0.08998406565776206, phi_add: 0.049352025902512996, dphi_roll: 0.27450883978726065, dphi_yaw: 0.051463857398215185, dphi_add: 0.060761523044200606, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9373161520823461, inter_leg: 1.1377320971302518, stance_knee: 0.9905478628676234, swing_knee: 1.0547997191805594, stance_ankle: 1.009130181407085, swing_ankle: 0.9786999692796435, hip_adduction: 0.9997938725134041}
    pd_gains:
      upper_body: {kp: 36.826295752653, kd: 1.0747362060423558}
      inter_leg: {kp: 28.092151382582667, kd: 0.26233246034530483}
      stance_knee: {kp: 39.61131492333731, kd: 1.2781800896557316}
      swing_knee: {kp: 2.6701908851209324, kd: 0.0629166174614807}
      stance_ankle: {kp: 34.44382026619767, kd: 0.4592270862266807}
      swing_ankle: {kp: 6.690032353985373, kd: 0.45654119756858325}
      hip_adduction: {kp: 15.622165495635693, kd: 1.1044860838250277}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13784735655807887, phi_a_st: 0.09040521389063577, dphi_b: -0.1507553375876554, dphi_k_st: 0.09335802266273248, dphi_k_sw: 0.10149372553726671, dphi_a_st: -0.09292447205382348, bias: -0.23478768066083353}
      inter_leg: {phi_t_st: 0.1625116613782773, phi_il: 0.06500474750626357, phi_k_st: 0.03667440154244848, phi_k_sw: -0.06546808625924151, phi_a_st: -0.004432474283435775, dphi_il: -0.2478629390157542, bias: 0.7329259370517676}
      stance_knee: {phi_k_st: -0.13139689452115538, dphi_k_st: 0.02159613471029085, bias: 0.14137746307831253}
      swing_knee: {phi_k_sw: 0.10640497557890208, dphi_k_sw: -0.02602590424871952, bias: -0.0918934863878324}
      stance_ankle: {phi_b: -0.014631644161856094, phi_k_st: -0.06027032175255149, phi_a_st: 0.16196782923124436, phi_a_sw: 0.13272078979439556, dphi_t_st: 0.0373107244538302, dphi_il: 0.0698957367605817, dphi_k_st: -0.15073590569695955, dphi_a_st: -0.01190392181202077, dphi_a_sw: 0.04763293976721346, bias: -0.4106386612449459}
      swing_ankle: {phi_a_sw: -0.11330049218472292, dphi_a_sw: 0.026392647349598234, bias: -0.029440164664245844}
      hip_adduction: {phi_a_st: 0.07416196333766427, dphi_a_st: 0.12009707766305447, phi_roll: 0.0008887202086133718, phi_yaw: -0.0785664379311533, phi_add: 0.11904107149179693, dphi_roll: 0.28706691053553646, dphi_yaw: 0.07089535595652732, dphi_add: 0.04633947554267589, bias: 0.2016424142115745}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.932892786779316, inter_leg: 1.142321204232697, stance_knee: 1.001477486347862, swing_knee: 1.0576538405894753, stance_ankle: 0.9930198311123272, swing_ankle: 1.0007510567467832, hip_adduction: 1.0070528751158865}
    pd_gains:
      upper_body: {kp: 36.8606758609358, kd: 1.0511597436720355}
      inter_leg: {kp: 28.07666867634428, kd: 0.25388509490570027}
      stance_knee: {kp: 39.5968937541917, kd: 1.2958343065402929}
      swing_knee: {kp: 2.685019048273196, kd: 0.05364584956331206}
      stance_ankle: {kp: 34.411413895829966, kd: 0.4705833741742245}
      swing_ankle: {kp: 6.704805634435425, kd: 0.4366862546660087}
      hip_adduction: {kp: 15.623670204999147, kd: 1.0880177338909973}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13557267512589424, phi_a_st: 0.060539917367751155, dphi_b: -0.1510473263269131, dphi_k_st: 0.07766233819942887, dphi_k_sw: 0.10216943564125501, dphi_a_st: -0.08455747567260201, bias: -0.224341850273507}
      inter_leg: {phi_t_st: 0.1538382433100381, phi_il: 0.06202386563694418, phi_k_st: 0.021931375806273842, phi_k_sw: -0.0748042614399613, phi_a_st: 0.011856060923394597, dphi_il: -0.24774599800228825, bias: 0.7267518794390497}
      stance_knee: {phi_k_st: -0.12741123311088287, dphi_k_st: 0.06932377433363314, bias: 0.11094718179376639}
      swing_knee: {phi_k_sw: 0.08659046628555242, dphi_k_sw: -0.02767587496059748, bias: -0.09211208115258579}
      stance_ankle: {phi_b: -0.04169566988691416, phi_k_st: -0.07595026474756802, phi_a_st: 0.137045914108843, phi_a_sw: 0.13121679700648775, dphi_t_st: 0.055347726484874925, dphi_il: 0.06272369874702402, dphi_k_st: -0.15820618129045655, dphi_a_st: -0.02030271652791557, dphi_a_sw: 0.043178826851378825, bias: -0.4184891691357728}
      swing_ankle: {phi_a_sw: -0.11302680431683729, dphi_a_sw: 0.06248142988402442, bias: -0.060512965731116954}
      hip_adduction: {phi_a_st: 0.08046135919391972, dphi_a_st: 0.12313220598884313, phi_roll: -0.012346720931306177, phi_yaw: -0.08102180950883602, phi_add: 0.10168675613888134, dphi_roll: 0.300645080667334, dphi_yaw: 0.04805915006305842, dphi_add: 0.025181864192448306, bias: 0.18030179304111438}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200315485556217, inter_leg: 1.1166836491022654, stance_knee: 0.9780022520486349, swing_knee: 1.0283261896403775, stance_ankle: 0.9991724934286912, swing_ankle: 0.9730272430734671, hip_adduction: 1.0216990296125128}
    pd_gains:
      upper_body: {kp: 36.842113534229625, kd: 1.0952808347090224}
      inter_leg: {kp: 28.068519528161136, kd: 0.2525152510976166}
      stance_knee: {kp: 39.65444270851342, kd: 1.268042214549933}
      swing_knee: {kp: 2.6823967200415884, kd: 0.07096442810456441}
      stance_ankle: {kp: 34.45235159161656, kd: 0.4234324727251263}
      swing_ankle: {kp: 6.674207482988135, kd: 0.4446927708144312}
      hip_adduction: {kp: 15.585880990538971, kd: 1.0887506966841194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13650410625214912, phi_a_st: 0.07560079685786386, dphi_b: -0.13916512205562354, dphi_k_st: 0.06854997729334229, dphi_k_sw: 0.09497892604736495, dphi_a_st: -0.07486384795109224, bias: -0.21558430262825973}
      inter_leg: {phi_t_st: 0.1797372126948297, phi_il: 0.0716686335381177, phi_k_st: 0.02402200987278942, phi_k_sw: -0.06330797419707294, phi_a_st: -0.011500990444189067, dphi_il: -0.2806306807081803, bias: 0.735979415271324}
      stance_knee: {phi_k_st: -0.1517618551376995, dphi_k_st: 0.07655900560004092, bias: 0.10624515777389693}
      swing_knee: {phi_k_sw: 0.08441500780878591, dphi_k_sw: -0.07195300327903316, bias: -0.12791810526081981}
      stance_ankle: {phi_b: -0.03142018228521367, phi_k_st: -0.06111444000312458, phi_a_st: 0.15948541708290798, phi_a_sw: 0.1429429120282779, dphi_t_st: 0.03955237317796896, dphi_il: 0.04860229256913459, dphi_k_st: -0.16686737381446293, dphi_a_st: 0.016595651940485186, dphi_a_sw: 0.05789941917703741, bias: -0.42017000369977675}
      swing_ankle: {phi_a_sw: -0.10437477266759287, dphi_a_sw: 0.0656590333654169, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.026504743027791804, dphi_a_st: 0.050055993868978514, phi_roll: -0.0036518857895613743, phi_yaw: -0.05363250562992713, phi_add: 0.11142451458947349, dphi_roll: 0.2728570519121487, dphi_yaw: 0.05226162149105177, dphi_add: 0.013283692097315048, bias: 0.1542188604994571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9349310281268142, inter_leg: 1.1298829926261182, stance_knee: 0.9971730499036938, swing_knee: 1.0449552446351287, stance_ankle: 0.9906537107122918, swing_ankle: 0.9905655735539348, hip_adduction: 1.0184995920319022}
    pd_gains:
      upper_body: {kp: 36.85615147127538, kd: 1.075223791670923}
      inter_leg: {kp: 28.086093545836974, kd: 0.23815256730169818}
      stance_knee: {kp: 39.643228955947876, kd: 1.2675017992847526}
      swing_knee: {kp: 2.68125465727786, kd: 0.09435257790738755}
      stance_ankle: {kp: 34.44093156256501, kd: 0.4244550315879425}
      swing_ankle: {kp: 6.691585755516737, kd: 0.4398712915404961}
      hip_adduction: {kp: 15.589157175401118, kd: 1.0882122014069}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13033218890740064, phi_a_st: 0.09012142773249136, dphi_b: -0.15918456202257877, dphi_k_st: 0.07069770904405642, dphi_k_sw: 0.10399561739705306, dphi_a_st: -0.07697968951029305, bias: -0.23585062745407873}
      inter_leg: {phi_t_st: 0.16507698713594018, phi_il: 0.06527608917889068, phi_k_st: 0.01881994248109877, phi_k_sw: -0.06551286903257177, phi_a_st: -0.007191335079903459, dphi_il: -0.2884122417356678, bias: 0.7211072394863808}
      stance_knee: {phi_k_st: -0.13095605632750182, dphi_k_st: 0.021034428560396376, bias: 0.11540510120224133}
      swing_knee: {phi_k_sw: 0.1010555798883596, dphi_k_sw: -0.007263689965658734, bias: -0.12636156193852477}
      stance_ankle: {phi_b: -0.024177163502673307, phi_k_st: -0.07089293849836388, phi_a_st: 0.18327637054718632, phi_a_sw: 0.12371148331440904, dphi_t_st: 0.029045818309162565, dphi_il: 0.06992070471962848, dphi_k_st: -0.1618099871647176, dphi_a_st: -0.0043476218875005725, dphi_a_sw: 0.05319833646925988, bias: -0.4000858265640314}
      swing_ankle: {phi_a_sw: -0.0870585047521373, dphi_a_sw: 0.05911182779764911, bias: -0.04532636010610592}
      hip_adduction: {phi_a_st: 0.06342914211432034, dphi_a_st: 0.04775500319607382, phi_roll: -0.0268919975318804, phi_yaw: -0.06356823881066768, phi_add: 0.09694635557294258, dphi_roll: 0.29842611593912405, dphi_yaw: 0.07504517405923135, dphi_add: 0.03381620565037182, bias: 0.17438433398767766}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.140899472722509, stance_knee: 1.0034386899378813, swing_knee: 1.0283261896403775, stance_ankle: 1.0141374002945216, swing_ankle: 0.9768390015874884, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.103160975915329}
      inter_leg: {kp: 28.020161849996114, kd: 0.25815330188347846}
      stance_knee: {kp: 39.59163541555501, kd: 1.265184970845875}
      swing_knee: {kp: 2.6748296209109728, kd: 0.07326378908375955}
      stance_ankle: {kp: 34.394100581100325, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.674207482988135, kd: 0.44931804862597285}
      hip_adduction: {kp: 15.57043498221149, kd: 1.0887506966841194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13557523498228885, phi_a_st: 0.07560079685786386, dphi_b: -0.11585754170661933, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.09702548184006551, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.1581132214530758, phi_il: 0.053043672713408645, phi_k_st: 0.03464034277837244, phi_k_sw: -0.04725597427236128, phi_a_st: 0.026869851948956438, dphi_il: -0.2502585490308702, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13587091660469194, dphi_k_st: 0.02501644475169897, bias: 0.13403450602082376}
      swing_knee: {phi_k_sw: 0.08990366631923069, dphi_k_sw: -0.018731135258876774, bias: -0.12791810526081981}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05898895628318631, phi_a_st: 0.16691182256594303, phi_a_sw: 0.11457396404883147, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.16010433130884122, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.043850211501241444, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.05422461197832516, dphi_a_sw: 0.050384563136699284, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.055663798871901926, phi_roll: -0.013178382253403606, phi_yaw: -0.07180293662422144, phi_add: 0.04921152432930201, dphi_roll: 0.2728570519121487, dphi_yaw: 0.051463857398215185, dphi_add: 0.06204232845497574, bias: 0.1651732416329889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1364312668205356, stance_knee: 1.0321246099559294, swing_knee: 1.0283261896403775, stance_ankle: 1.00333604396596, swing_ankle: 0.9955464321575326, hip_adduction: 1.034907487806271}
    pd_gains:
      upper_body: {kp: 36.842113534229625, kd: 1.0952808347090224}
      inter_leg: {kp: 28.06193997389582, kd: 0.25815330188347846}
      stance_knee: {kp: 39.60621345160772, kd: 1.2559356114917581}
      swing_knee: {kp: 2.683837321990836, kd: 0.086572119316323}
      stance_ankle: {kp: 34.442458006025944, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.44931804862597285}
      hip_adduction: {kp: 15.57043498221149, kd: 1.0887506966841194}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13667967441813228, phi_a_st: 0.06769145846027433, dphi_b: -0.13916512205562354, dphi_k_st: 0.04944199788836265, dphi_k_sw: 0.09497892604736495, dphi_a_st: -0.07486384795109224, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.1581132214530758, phi_il: 0.0586388005829532, phi_k_st: 0.02402200987278942, phi_k_sw: -0.0827190217274352, phi_a_st: 0.026869851948956438, dphi_il: -0.235257624100736, bias: 0.735979415271324}
      stance_knee: {phi_k_st: -0.1517618551376995, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.050085991062351995, bias: -0.1299076213808286}
      stance_ankle: {phi_b: -0.03142018228521367, phi_k_st: -0.06111444000312458, phi_a_st: 0.17657058895186506, phi_a_sw: 0.11457396404883147, dphi_t_st: 0.03955237317796896, dphi_il: 0.08073194878483196, dphi_k_st: -0.15765709507469627, dphi_a_st: -0.005285236744934509, dphi_a_sw: 0.06512765264128573, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.05422461197832516, dphi_a_sw: 0.04487174148443287, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.07011544926279066, dphi_a_st: 0.050055993868978514, phi_roll: -0.03470309161143094, phi_yaw: -0.09078626678866325, phi_add: 0.11142451458947349, dphi_roll: 0.30153284445930817, dphi_yaw: 0.05541819158024062, dphi_add: 0.06204232845497574, bias: 0.1651732416329889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.10825982964294, stance_knee: 0.9830136345801884, swing_knee: 1.0710462236414178, stance_ankle: 0.959149830025687, swing_ankle: 0.9812713865952244, hip_adduction: 1.0201087682423504}
    pd_gains:
      upper_body: {kp: 36.83182431442006, kd: 1.0780527687496473}
      inter_leg: {kp: 28.085493889748044, kd: 0.26159027609848995}
      stance_knee: {kp: 39.64443204097942, kd: 1.3048880718208529}
      swing_knee: {kp: 2.6823957389930855, kd: 0.07795988155456168}
      stance_ankle: {kp: 34.439470423245346, kd: 0.45039372397242855}
      swing_ankle: {kp: 6.685430950886054, kd: 0.44638761732301585}
      hip_adduction: {kp: 15.56131177034165, kd: 1.1114538792336155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14844714150568114, phi_a_st: 0.09066570671241901, dphi_b: -0.14630147982564282, dphi_k_st: 0.10216455548261674, dphi_k_sw: 0.0902390451762791, dphi_a_st: -0.09308368224222399, bias: -0.24337600932665487}
      inter_leg: {phi_t_st: 0.15160778226992982, phi_il: 0.06716718762344961, phi_k_st: 0.0072515223721328044, phi_k_sw: -0.05801712521893133, phi_a_st: 0.008369854269617555, dphi_il: -0.24865646651106077, bias: 0.7397983625519096}
      stance_knee: {phi_k_st: -0.12003917755868251, dphi_k_st: 0.0648581116995295, bias: 0.13771186735114427}
      swing_knee: {phi_k_sw: 0.10588116697831973, dphi_k_sw: -0.08432728279941937, bias: -0.09371795422291411}
      stance_ankle: {phi_b: -0.025887138485323882, phi_k_st: -0.06615899317092744, phi_a_st: 0.19517424110431267, phi_a_sw: 0.13848321386473345, dphi_t_st: 0.037703703210430144, dphi_il: 0.0643595182910165, dphi_k_st: -0.1502120577780246, dphi_a_st: -0.0003077599416264295, dphi_a_sw: 0.05328506838801928, bias: -0.4073595032491413}
      swing_ankle: {phi_a_sw: -0.11493351139732057, dphi_a_sw: 0.05450116427709992, bias: -0.023805969761699255}
      hip_adduction: {phi_a_st: 0.02954931673493253, dphi_a_st: 0.12317417031877878, phi_roll: -0.0042355637640058875, phi_yaw: -0.08936467069206375, phi_add: 0.10846801463756274, dphi_roll: 0.31973427819188655, dphi_yaw: 0.06530137572084324, dphi_add: 0.05199953187249848, bias: 0.1940238648684276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157016952203999, inter_leg: 1.1234066653220545, stance_knee: 1.0290655665506472, swing_knee: 1.0427379851462886, stance_ankle: 1.018904486279435, swing_ankle: 0.9879049767066849, hip_adduction: 1.0399080465233979}
    pd_gains:
      upper_body: {kp: 36.85045110019001, kd: 1.1024852140149377}
      inter_leg: {kp: 28.06305606008289, kd: 0.2737482271157162}
      stance_knee: {kp: 39.61481262260813, kd: 1.2698203789263882}
      swing_knee: {kp: 2.6790076955617463, kd: 0.08664118651900128}
      stance_ankle: {kp: 34.44133843564594, kd: 0.45114965461788425}
      swing_ankle: {kp: 6.7003901179384, kd: 0.43623538852430493}
      hip_adduction: {kp: 15.579704870006363, kd: 1.121804066445413}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13157553472916128, phi_a_st: 0.07074141316363794, dphi_b: -0.1229230362414404, dphi_k_st: 0.05248838543266782, dphi_k_sw: 0.10708001839489811, dphi_a_st: -0.06307939917755591, bias: -0.21186560668777818}
      inter_leg: {phi_t_st: 0.12840123772781467, phi_il: 0.052438163292701796, phi_k_st: 0.005904216990534676, phi_k_sw: -0.052559538419461024, phi_a_st: 0.008464168713650836, dphi_il: -0.2298330958007726, bias: 0.7278401830142885}
      stance_knee: {phi_k_st: -0.12958150151682532, dphi_k_st: 0.06833330852320284, bias: 0.11093057700629558}
      swing_knee: {phi_k_sw: 0.08993107718555496, dphi_k_sw: -0.07453452725802313, bias: -0.13489133270356884}
      stance_ankle: {phi_b: -0.007461997881931358, phi_k_st: -0.05497725261627579, phi_a_st: 0.1802850156646945, phi_a_sw: 0.14549788223577306, dphi_t_st: 0.03809458211721475, dphi_il: 0.07546686542777185, dphi_k_st: -0.16092468833617118, dphi_a_st: -0.003387572678363646, dphi_a_sw: 0.059940192977495234, bias: -0.40167865061934094}
      swing_ankle: {phi_a_sw: -0.05305046926987483, dphi_a_sw: 0.0291547907788878, bias: -0.02262157970068668}
      hip_adduction: {phi_a_st: 0.06670652612089735, dphi_a_st: 0.06359635430420613, phi_roll: -0.0374281148429611, phi_yaw: -0.09686237763588385, phi_add: 0.03767508315455115, dphi_roll: 0.30446155016364207, dphi_yaw: 0.05507384177411035, dphi_add: 0.05923548874099675, bias: 0.16358062270562485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1378915531920963, stance_knee: 1.012161823220417, swing_knee: 1.0518388502185618, stance_ankle: 1.0141374002945216, swing_ankle: 0.9741296237442898, hip_adduction: 1.0121762235755072}
    pd_gains:
      upper_body: {kp: 36.833260161904235, kd: 1.0745587362423183}
      inter_leg: {kp: 28.084643071712403, kd: 0.2590257029080952}
      stance_knee: {kp: 39.614964324633114, kd: 1.268153685302643}
      swing_knee: {kp: 2.6949205585814955, kd: 0.08157582586153207}
      stance_ankle: {kp: 34.4319645696679, kd: 0.453963120228915}
      swing_ankle: {kp: 6.680426564479195, kd: 0.41573849211020353}
      hip_adduction: {kp: 15.555030851061957, kd: 1.1023491669648091}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14103247133004992, phi_a_st: 0.05603178487616607, dphi_b: -0.15172383136201611, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10269445174301285, dphi_a_st: -0.07556700858527697, bias: -0.2372048428678657}
      inter_leg: {phi_t_st: 0.1360733424722885, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07029458321480302, phi_a_st: 0.030857673440857162, dphi_il: -0.2540535736320476, bias: 0.7292014591067117}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: -0.0007587907555541779, bias: 0.11692193005970851}
      swing_knee: {phi_k_sw: 0.09624642716936271, dphi_k_sw: -0.05717662222479848, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.029771056752159825, phi_k_st: -0.06190485004730618, phi_a_st: 0.16691182256594303, phi_a_sw: 0.12813830337884294, dphi_t_st: 0.03297734786313355, dphi_il: 0.06766255961595706, dphi_k_st: -0.1566661959228551, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.0375610175048107, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.06954800370661207, dphi_a_st: 0.06404651586493562, phi_roll: -0.04077109637187737, phi_yaw: -0.07180293662422144, phi_add: 0.07194357399535335, dphi_roll: 0.28583093241216684, dphi_yaw: 0.05714860937699604, dphi_add: 0.05212038523898539, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9297023773361486, inter_leg: 1.1406319427902847, stance_knee: 0.9888228937071059, swing_knee: 1.0704977313207293, stance_ankle: 0.992727344627001, swing_ankle: 0.9952577051157971, hip_adduction: 0.994039573625834}
    pd_gains:
      upper_body: {kp: 36.855574151789725, kd: 1.097740126715531}
      inter_leg: {kp: 28.074365897279453, kd: 0.2600026011013631}
      stance_knee: {kp: 39.58935874919689, kd: 1.2886367716995049}
      swing_knee: {kp: 2.6889638622759064, kd: 0.08153459814908526}
      stance_ankle: {kp: 34.4361096991598, kd: 0.428455945012967}
      swing_ankle: {kp: 6.701566705624317, kd: 0.4330323155408619}
      hip_adduction: {kp: 15.565588810655171, kd: 1.0998384554088005}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14765460305367364, phi_a_st: 0.08011505528559579, dphi_b: -0.12129440871415835, dphi_k_st: 0.06838237944441604, dphi_k_sw: 0.10476101485321854, dphi_a_st: -0.0679060555083602, bias: -0.2187083347053419}
      inter_leg: {phi_t_st: 0.1386611634098004, phi_il: 0.06356325390426674, phi_k_st: 0.0065183533448484095, phi_k_sw: -0.0729946328054311, phi_a_st: 0.014272321615870198, dphi_il: -0.2646442061950732, bias: 0.7235351073099442}
      stance_knee: {phi_k_st: -0.1134010758792772, dphi_k_st: 0.06455327948880522, bias: 0.07935978625283746}
      swing_knee: {phi_k_sw: 0.08670732918108205, dphi_k_sw: -0.06972945223694518, bias: -0.09016186141083082}
      stance_ankle: {phi_b: -0.028677740632344476, phi_k_st: -0.05037990197250394, phi_a_st: 0.14796778686921286, phi_a_sw: 0.11481505443785701, dphi_t_st: 0.041453938911273545, dphi_il: 0.061775437189052554, dphi_k_st: -0.14836083780074255, dphi_a_st: 0.004813650122698623, dphi_a_sw: 0.03559678300083854, bias: -0.4066310872533956}
      swing_ankle: {phi_a_sw: -0.092388230344953, dphi_a_sw: 0.06226324306283088, bias: -0.019482115821724384}
      hip_adduction: {phi_a_st: 0.06665213606754922, dphi_a_st: 0.027274448072959624, phi_roll: -0.03178789178084172, phi_yaw: -0.08897870064109362, phi_add: 0.08067999816813698, dphi_roll: 0.3120251550262509, dphi_yaw: 0.053723534476824306, dphi_add: 0.061212629433809715, bias: 0.18708973133851708}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9333452480251997, inter_leg: 1.1328882850071453, stance_knee: 0.989209159041551, swing_knee: 1.015247881014163, stance_ankle: 0.9916017029519587, swing_ankle: 0.9882078749047859, hip_adduction: 0.9939031072126697}
    pd_gains:
      upper_body: {kp: 36.86600577899676, kd: 1.0783126760387451}
      inter_leg: {kp: 28.094801600937448, kd: 0.23403023610853688}
      stance_knee: {kp: 39.58460280187002, kd: 1.2770086066154724}
      swing_knee: {kp: 2.669568394391585, kd: 0.04504320110050346}
      stance_ankle: {kp: 34.43671284494284, kd: 0.44335392662697765}
      swing_ankle: {kp: 6.67469796824227, kd: 0.4364653594673525}
      hip_adduction: {kp: 15.587412980141474, kd: 1.0724007044778532}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12631095034458906, phi_a_st: 0.07706652885250484, dphi_b: -0.11890658369335509, dphi_k_st: 0.07002893333792734, dphi_k_sw: 0.11233752494216631, dphi_a_st: -0.09432215515716105, bias: -0.21736277009750063}
      inter_leg: {phi_t_st: 0.14975018108907415, phi_il: 0.08166952692976645, phi_k_st: 0.020290121170069612, phi_k_sw: -0.0785079009160634, phi_a_st: 0.006871381379956462, dphi_il: -0.2792544359377223, bias: 0.7222305361966209}
      stance_knee: {phi_k_st: -0.11061188668416015, dphi_k_st: 0.013104225699579948, bias: 0.12260445237736466}
      swing_knee: {phi_k_sw: 0.10037070253874618, dphi_k_sw: -0.06693800676390722, bias: -0.14109225473615733}
      stance_ankle: {phi_b: -0.01774745580933594, phi_k_st: -0.050682165313637555, phi_a_st: 0.14760367612849198, phi_a_sw: 0.11435308294301243, dphi_t_st: 0.036038564936688285, dphi_il: 0.07091248873007167, dphi_k_st: -0.1697846228629077, dphi_a_st: 0.004027305226442643, dphi_a_sw: 0.03122755413066559, bias: -0.39586391683949995}
      swing_ankle: {phi_a_sw: -0.05506344748500194, dphi_a_sw: 0.0540076244960123, bias: -0.02349618004501221}
      hip_adduction: {phi_a_st: 0.06210869990125224, dphi_a_st: 0.09398985058645788, phi_roll: -0.027299188186464728, phi_yaw: -0.0955875285789293, phi_add: 0.04372712182315703, dphi_roll: 0.27957587802815204, dphi_yaw: 0.07662808499652712, dphi_add: 0.06924715165011777, bias: 0.17574334984927606}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9429815251644714, inter_leg: 1.1486345723094646, stance_knee: 1.0034386899378813, swing_knee: 1.0574107432384208, stance_ankle: 0.9682167529139766, swing_ankle: 0.9768390015874884, hip_adduction: 1.006603959395327}
    pd_gains:
      upper_body: {kp: 36.8368496813821, kd: 1.0470074190859942}
      inter_leg: {kp: 28.020161849996114, kd: 0.2519623312487574}
      stance_knee: {kp: 39.62263557429394, kd: 1.287566431489585}
      swing_knee: {kp: 2.727109246649791, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.44854354254768, kd: 0.4552777382427605}
      swing_ankle: {kp: 6.683211968099216, kd: 0.4040770745783048}
      hip_adduction: {kp: 15.618157217196535, kd: 1.1063656046169295}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1497345475818665, phi_a_st: 0.06296419169880055, dphi_b: -0.11585754170661933, dphi_k_st: 0.07426086459738349, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.08154457639800097, bias: -0.23858413411226986}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.06704964046213605, phi_k_st: 0.028088810118773573, phi_k_sw: -0.07081241524917385, phi_a_st: 0.028576881520259747, dphi_il: -0.24465003634189147, bias: 0.7215465960618511}
      stance_knee: {phi_k_st: -0.12113119061309695, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.007877205612189964, bias: -0.08350507562321038}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.0764129814020275, phi_a_st: 0.17211649009868077, phi_a_sw: 0.142585825851361, dphi_t_st: 0.02963723856607841, dphi_il: 0.0643709635883626, dphi_k_st: -0.1667494751120264, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04391936175343184, bias: -0.4181903569585557}
      swing_ankle: {phi_a_sw: -0.1157265137296454, dphi_a_sw: 0.04918684417343979, bias: -0.0604903259626209}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.11800276451605309, phi_roll: -0.015875991441306612, phi_yaw: -0.06821076977408778, phi_add: 0.05824973385243904, dphi_roll: 0.299546956415419, dphi_yaw: 0.04821748332772273, dphi_add: 0.026816584207214576, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200315485556217, inter_leg: 1.140899472722509, stance_knee: 0.9840639197709028, swing_knee: 1.0283261896403775, stance_ankle: 1.00333604396596, swing_ankle: 0.9856358242718275, hip_adduction: 1.0732292070012504}
    pd_gains:
      upper_body: {kp: 36.842113534229625, kd: 1.0869838997179222}
      inter_leg: {kp: 28.092038110550412, kd: 0.25815330188347846}
      stance_knee: {kp: 39.58962952336474, kd: 1.2922741092387586}
      swing_knee: {kp: 2.681974731041311, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.41775013714768, kd: 0.4655556427215901}
      swing_ankle: {kp: 6.674207482988135, kd: 0.44931804862597285}
      hip_adduction: {kp: 15.568997330507218, kd: 1.0877563040780422}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13557523498228885, phi_a_st: 0.07560079685786386, dphi_b: -0.12159081563381208, dphi_k_st: 0.06854997729334229, dphi_k_sw: 0.09790640243595751, dphi_a_st: -0.07486384795109224, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.14630797213764757, phi_il: 0.06481019638936225, phi_k_st: 0.012216718794761224, phi_k_sw: -0.0827190217274352, phi_a_st: 0.013296585933702205, dphi_il: -0.2766105647448943, bias: 0.735979415271324}
      stance_knee: {phi_k_st: -0.11539223056185488, dphi_k_st: 0.06668422156902937, bias: 0.11059173328250269}
      swing_knee: {phi_k_sw: 0.08578808348256783, dphi_k_sw: -0.06836277751149358, bias: -0.09116479790262011}
      stance_ankle: {phi_b: -0.026293854604888554, phi_k_st: -0.04904394198574156, phi_a_st: 0.14219325152540777, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.05494718449533883, dphi_il: 0.06516600502329147, dphi_k_st: -0.18548931619196482, dphi_a_st: -0.002847068178355168, dphi_a_sw: 0.05279007219820567, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.09125882684583903, dphi_a_sw: 0.04487174148443287, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.06797878724001534, dphi_a_st: 0.050055993868978514, phi_roll: -0.013178382253403606, phi_yaw: -0.09078626678866325, phi_add: 0.09969850859106488, dphi_roll: 0.3027931341831704, dphi_yaw: 0.06826211602406924, dphi_add: 0.06204232845497574, bias: 0.1651732416329889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9318369139739888, inter_leg: 1.1168777043545475, stance_knee: 0.9991580704971084, swing_knee: 1.0502487998800984, stance_ankle: 0.9610848556799193, swing_ankle: 0.9787130942273468, hip_adduction: 1.0214210262411392}
    pd_gains:
      upper_body: {kp: 36.82890046754699, kd: 1.07390737676807}
      inter_leg: {kp: 28.084281415479865, kd: 0.265194200675721}
      stance_knee: {kp: 39.64902361874598, kd: 1.2651602408118043}
      swing_knee: {kp: 2.6824295889148866, kd: 0.06578638622761888}
      stance_ankle: {kp: 34.447622733772974, kd: 0.4447434625693091}
      swing_ankle: {kp: 6.674972837086498, kd: 0.4502448555731663}
      hip_adduction: {kp: 15.557934856035924, kd: 1.1014390010218644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13918227076313416, phi_a_st: 0.09232123922733386, dphi_b: -0.11697059113991896, dphi_k_st: 0.07445363951011166, dphi_k_sw: 0.11552756589060564, dphi_a_st: -0.08890918213198068, bias: -0.23113127558012622}
      inter_leg: {phi_t_st: 0.16256613546258666, phi_il: 0.06606000408202974, phi_k_st: 0.016859989720112, phi_k_sw: -0.06518351320215192, phi_a_st: 0.005506693024206867, dphi_il: -0.2550539336125221, bias: 0.7457735467922758}
      stance_knee: {phi_k_st: -0.13653717224494158, dphi_k_st: 0.06218537473801289, bias: 0.14049566911935274}
      swing_knee: {phi_k_sw: 0.06695152497868576, dphi_k_sw: -0.08207879891789376, bias: -0.07564632328328608}
      stance_ankle: {phi_b: -0.028481248901945557, phi_k_st: -0.04967438193237975, phi_a_st: 0.136907449130589, phi_a_sw: 0.14062346345640278, dphi_t_st: 0.03282358525653033, dphi_il: 0.06866205428554263, dphi_k_st: -0.1531419599958817, dphi_a_st: -0.0016787441373572068, dphi_a_sw: 0.05595811712690157, bias: -0.3813790329075684}
      swing_ankle: {phi_a_sw: -0.03928638496309321, dphi_a_sw: 0.06442554664284962, bias: -0.03169035453021823}
      hip_adduction: {phi_a_st: 0.03659127494243966, dphi_a_st: 0.11824652221842047, phi_roll: 0.00017100880943656546, phi_yaw: -0.08872801971885899, phi_add: 0.09142097195066745, dphi_roll: 0.2938130990068424, dphi_yaw: 0.06446541526357308, dphi_add: 0.008010900176906423, bias: 0.14292428388904296}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9378642029313453, inter_leg: 1.1330259556698505, stance_knee: 0.9840639197709028, swing_knee: 1.0283261896403775, stance_ankle: 1.00333604396596, swing_ankle: 0.9876640087973194, hip_adduction: 1.0715388839698383}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.0869838997179222}
      inter_leg: {kp: 28.08306912267012, kd: 0.25917140111935516}
      stance_knee: {kp: 39.59163541555501, kd: 1.2559356114917581}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.394100581100325, kd: 0.4234324727251263}
      swing_ankle: {kp: 6.682104815833047, kd: 0.4444050784540477}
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
      upper_body: {phi_b: 0.13557523498228885, phi_a_st: 0.07560079685786386, dphi_b: -0.13916512205562354, dphi_k_st: 0.07442911108208254, dphi_k_sw: 0.09497892604736495, dphi_a_st: -0.07486384795109224, bias: -0.2167791865842635}
      inter_leg: {phi_t_st: 0.1581132214530758, phi_il: 0.0716686335381177, phi_k_st: 0.02402200987278942, phi_k_sw: -0.04962659127575883, phi_a_st: 0.026869851948956438, dphi_il: -0.24835986828127482, bias: 0.7221033293141169}
      stance_knee: {phi_k_st: -0.10479704716636006, dphi_k_st: 0.07655900560004092, bias: 0.10893627156921705}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.050085991062351995, bias: -0.07643230832297472}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.06111444000312458, phi_a_st: 0.1651952784159432, phi_a_sw: 0.11607021259194393, dphi_t_st: 0.03676397702106543, dphi_il: 0.06516600502329147, dphi_k_st: -0.18548931619196482, dphi_a_st: -0.0031712893658247575, dphi_a_sw: 0.04743852577716944, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.05422461197832516, dphi_a_sw: 0.05284875269699645, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.00795980745782095, dphi_a_st: 0.08951643847554341, phi_roll: -0.013178382253403606, phi_yaw: -0.053047059523409185, phi_add: 0.04828380424143457, dphi_roll: 0.2728570519121487, dphi_yaw: 0.06826211602406924, dphi_add: 0.06204232845497574, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.1347068274771897, stance_knee: 0.9849703829894911, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9742577871059732, hip_adduction: 1.0343013967154338}
    pd_gains:
      upper_body: {kp: 36.8629275152582, kd: 1.0969909320031561}
      inter_leg: {kp: 28.076145313965775, kd: 0.2519623312487574}
      stance_knee: {kp: 39.63967143401343, kd: 1.287566431489585}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.679741380738231, kd: 0.4538276510436115}
      hip_adduction: {kp: 15.61824929978226, kd: 1.1113083666636372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13654824984286765, phi_a_st: 0.060375225811650814, dphi_b: -0.11585754170661933, dphi_k_st: 0.0711408102145648, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.1174993174407409, bias: -0.2160040670553148}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.08057874149579156, phi_k_st: 0.015774979856478136, phi_k_sw: -0.063255996171223, phi_a_st: 0.02447047467562471, dphi_il: -0.23414679087889376, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.1420196907482348, dphi_k_st: 0.020590027030051465, bias: 0.12400410443488089}
      swing_knee: {phi_k_sw: 0.07076296463214962, dphi_k_sw: -0.007877205612189964, bias: -0.08030335102719767}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.05347594094915582, phi_a_st: 0.15323874347856817, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.035128062083128436, dphi_il: 0.0643709635883626, dphi_k_st: -0.17944119141685808, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04391936175343184, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.04801268962053049, dphi_a_sw: 0.019998012714810998, bias: -0.03627169304533335}
      hip_adduction: {phi_a_st: 0.011494549886615076, dphi_a_st: 0.08293631613806104, phi_roll: -0.015875991441306612, phi_yaw: -0.08052673997595355, phi_add: 0.08762584636955073, dphi_roll: 0.29646554769219663, dphi_yaw: 0.051463857398215185, dphi_add: 0.04952287973470605, bias: 0.15673281730468935}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.961198252143512, inter_leg: 1.11254217685507, stance_knee: 0.974815940011366, swing_knee: 1.0542566665736752, stance_ankle: 0.9985112634330322, swing_ankle: 0.9850815311829094, hip_adduction: 1.009693825925877}
    pd_gains:
      upper_body: {kp: 36.84412181693557, kd: 1.0791341815763724}
      inter_leg: {kp: 28.06884601533921, kd: 0.2486447109664978}
      stance_knee: {kp: 39.65406767589045, kd: 1.2723735905371663}
      swing_knee: {kp: 2.6804547911291405, kd: 0.07646936610455765}
      stance_ankle: {kp: 34.448466606204, kd: 0.46146061282109496}
      swing_ankle: {kp: 6.695996234655236, kd: 0.4505542436789048}
      hip_adduction: {kp: 15.588519028973353, kd: 1.0632959616618944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14182588703730842, phi_a_st: 0.10410081505213915, dphi_b: -0.1497934776257405, dphi_k_st: 0.09110967772281499, dphi_k_sw: 0.10955176729770694, dphi_a_st: -0.0658551413805431, bias: -0.2445388621440731}
      inter_leg: {phi_t_st: 0.1850075268005196, phi_il: 0.07565513155529971, phi_k_st: 0.02210768713183943, phi_k_sw: -0.058089440072768256, phi_a_st: 0.01825862401366226, dphi_il: -0.2480724649427523, bias: 0.7261387353580315}
      stance_knee: {phi_k_st: -0.1406493818201507, dphi_k_st: 0.043350449408854505, bias: 0.10891282048007397}
      swing_knee: {phi_k_sw: 0.09100290818138271, dphi_k_sw: -0.03868080229514156, bias: -0.1179013419685784}
      stance_ankle: {phi_b: -0.02783559653313406, phi_k_st: -0.059066973065393005, phi_a_st: 0.17810320077599442, phi_a_sw: 0.13645205371200153, dphi_t_st: 0.0797732495914473, dphi_il: 0.06185100349864585, dphi_k_st: -0.16281149023210068, dphi_a_st: -0.011995843583167456, dphi_a_sw: 0.034584555349463114, bias: -0.4210052527386428}
      swing_ankle: {phi_a_sw: -0.04894727344928345, dphi_a_sw: 0.03923872925278153, bias: -0.01748791323137219}
      hip_adduction: {phi_a_st: 0.03602198929802217, dphi_a_st: 0.07137788172353873, phi_roll: -0.003587969432215904, phi_yaw: -0.08435552188786342, phi_add: 0.10474892393841909, dphi_roll: 0.2659875836081772, dphi_yaw: 0.06816713261273204, dphi_add: 0.0169945882388126, bias: 0.15006691485751628}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296360949646153, inter_leg: 1.1398501860315466, stance_knee: 0.9862436128493504, swing_knee: 1.0541138855465348, stance_ankle: 1.0050493953695407, swing_ankle: 0.9851347173474246, hip_adduction: 1.0330765696073754}
    pd_gains:
      upper_body: {kp: 36.85346372562771, kd: 1.0963881117662726}
      inter_leg: {kp: 28.0794396706844, kd: 0.2503313800870294}
      stance_knee: {kp: 39.613980576972395, kd: 1.2640757772904494}
      swing_knee: {kp: 2.6854108514196957, kd: 0.0759998998263421}
      stance_ankle: {kp: 34.460958014984, kd: 0.4348702390465937}
      swing_ankle: {kp: 6.679750109141998, kd: 0.4374561130954352}
      hip_adduction: {kp: 15.585711869406193, kd: 1.1140066118649548}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12590594954133708, phi_a_st: 0.07827469035006342, dphi_b: -0.12583788492540987, dphi_k_st: 0.07456726312301294, dphi_k_sw: 0.09811608347632365, dphi_a_st: -0.07071227462504519, bias: -0.2117688008629687}
      inter_leg: {phi_t_st: 0.1446265395945862, phi_il: 0.06889367023007463, phi_k_st: 0.019019936734414523, phi_k_sw: -0.06310124330344706, phi_a_st: -0.004400884553735453, dphi_il: -0.28195261500528207, bias: 0.7192854102974976}
      stance_knee: {phi_k_st: -0.1163421083273539, dphi_k_st: 0.021186980631421302, bias: 0.11434579494085752}
      swing_knee: {phi_k_sw: 0.06826623584061363, dphi_k_sw: -0.07269454169093881, bias: -0.13082660226665907}
      stance_ankle: {phi_b: -0.023124842342202953, phi_k_st: -0.03802691149801152, phi_a_st: 0.15442799113692557, phi_a_sw: 0.12091901840210166, dphi_t_st: 0.032309378079219034, dphi_il: 0.06333231457115651, dphi_k_st: -0.1803912152402016, dphi_a_st: -0.008861121759969648, dphi_a_sw: 0.052717311526038736, bias: -0.41149405438329617}
      swing_ankle: {phi_a_sw: -0.040929907242869455, dphi_a_sw: 0.01904762831472892, bias: -0.028854694703990155}
      hip_adduction: {phi_a_st: 0.0698899122284131, dphi_a_st: 0.08187164724998848, phi_roll: -0.012703042109831694, phi_yaw: -0.09533509884235011, phi_add: 0.1056054086092642, dphi_roll: 0.2963717142086795, dphi_yaw: 0.059330181972513316, dphi_add: 0.03761541813177102, bias: 0.17836975928831394}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9374715098952262, inter_leg: 1.1461575970234097, stance_knee: 1.0129089920778622, swing_knee: 1.0564660243433563, stance_ankle: 0.9615465210085767, swing_ankle: 0.9623026682899778, hip_adduction: 0.9949272064944286}
    pd_gains:
      upper_body: {kp: 36.84195783023715, kd: 1.10165995704928}
      inter_leg: {kp: 28.028206332603208, kd: 0.24244864695806032}
      stance_knee: {kp: 39.6429467199096, kd: 1.2620835675543105}
      swing_knee: {kp: 2.6819811401261724, kd: 0.07016135181934235}
      stance_ankle: {kp: 34.43342863865251, kd: 0.4561244127284913}
      swing_ankle: {kp: 6.655792137818948, kd: 0.44572015910203094}
      hip_adduction: {kp: 15.575982510113061, kd: 1.1029644640978475}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13022725721836848, phi_a_st: 0.05814423403399279, dphi_b: -0.12420728814327098, dphi_k_st: 0.045314598465576096, dphi_k_sw: 0.1054881707135941, dphi_a_st: -0.10859003864806054, bias: -0.22037654295045792}
      inter_leg: {phi_t_st: 0.13545850779320043, phi_il: 0.0557033203870445, phi_k_st: 0.04548553702883797, phi_k_sw: -0.04689810017436152, phi_a_st: 0.01933401644592095, dphi_il: -0.26221381955828615, bias: 0.7103318324124631}
      stance_knee: {phi_k_st: -0.10357037531516773, dphi_k_st: -0.003729369407209565, bias: 0.12404613944752359}
      swing_knee: {phi_k_sw: 0.0950001026885925, dphi_k_sw: -0.01359294992317106, bias: -0.1218791189185823}
      stance_ankle: {phi_b: -0.013325878276926908, phi_k_st: -0.060241726621890763, phi_a_st: 0.17454874888437666, phi_a_sw: 0.14025987340645005, dphi_t_st: 0.01870016387915521, dphi_il: 0.09127546462755613, dphi_k_st: -0.15627267827279528, dphi_a_st: 0.004458314329945994, dphi_a_sw: 0.04581784306428131, bias: -0.39807216273706847}
      swing_ankle: {phi_a_sw: -0.045821561984154074, dphi_a_sw: 0.04965579721101544, bias: -0.033790017448964246}
      hip_adduction: {phi_a_st: 0.0765638082774632, dphi_a_st: 0.05377798727798061, phi_roll: -0.007536326365529766, phi_yaw: -0.07405790041407816, phi_add: 0.06849923409215138, dphi_roll: 0.287483178182356, dphi_yaw: 0.06254510688305069, dphi_add: 0.05159095070309642, bias: 0.1662075714985444}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9673450122830999, inter_leg: 1.1321994713061787, stance_knee: 0.9799817466975317, swing_knee: 1.0456025118918355, stance_ankle: 0.9679815813690547, swing_ankle: 0.98149507800516, hip_adduction: 1.0814658427621515}
    pd_gains:
      upper_body: {kp: 36.83294363921239, kd: 1.0891218576190924}
      inter_leg: {kp: 28.043907469104333, kd: 0.2616230191757027}
      stance_knee: {kp: 39.58061296431834, kd: 1.2716109758619034}
      swing_knee: {kp: 2.682445182272845, kd: 0.07277161564799496}
      stance_ankle: {kp: 34.42844657433845, kd: 0.433909035575944}
      swing_ankle: {kp: 6.690960493858449, kd: 0.43683737625636465}
      hip_adduction: {kp: 15.565649645982209, kd: 1.08064536662964}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15852289284691357, phi_a_st: 0.0748939780249147, dphi_b: -0.1672691424261382, dphi_k_st: 0.07419386839360527, dphi_k_sw: 0.09728939028574718, dphi_a_st: -0.0717691915185, bias: -0.22173303975955466}
      inter_leg: {phi_t_st: 0.1318084245457248, phi_il: 0.06378166005443132, phi_k_st: 0.031167844195913518, phi_k_sw: -0.07561003137898092, phi_a_st: 0.03171794805136039, dphi_il: -0.256474685377649, bias: 0.7031905040519292}
      stance_knee: {phi_k_st: -0.12102324456868985, dphi_k_st: 0.034089072528888806, bias: 0.11193586213726232}
      swing_knee: {phi_k_sw: 0.08756540382576511, dphi_k_sw: -0.06358902454634943, bias: -0.09174521556318829}
      stance_ankle: {phi_b: 0.002481990083077141, phi_k_st: -0.055365556096008524, phi_a_st: 0.15270912774289772, phi_a_sw: 0.1129531873549821, dphi_t_st: 0.05563525547328919, dphi_il: 0.05965226418255467, dphi_k_st: -0.16669423887019222, dphi_a_st: -0.023759773429953703, dphi_a_sw: 0.04945492419218634, bias: -0.40076373967081885}
      swing_ankle: {phi_a_sw: -0.06193848633517456, dphi_a_sw: 0.04482055245189118, bias: -0.025173214791778763}
      hip_adduction: {phi_a_st: 0.08085948457102424, dphi_a_st: 0.059815197553320425, phi_roll: -0.0026523661124925975, phi_yaw: -0.07333676052820058, phi_add: 0.10062687892025682, dphi_roll: 0.30528119389718406, dphi_yaw: 0.0758517155828197, dphi_add: 0.05907866415667866, bias: 0.16778967086426633}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9505386445797345, inter_leg: 1.1671870508059938, stance_knee: 0.9940738351090465, swing_knee: 1.065961812310021, stance_ankle: 0.9747392929354441, swing_ankle: 0.9903814197041099, hip_adduction: 1.0259198760854606}
    pd_gains:
      upper_body: {kp: 36.843022293784045, kd: 1.090025376457418}
      inter_leg: {kp: 28.071387053047392, kd: 0.2488353143236657}
      stance_knee: {kp: 39.61131815224765, kd: 1.2904555815930903}
      swing_knee: {kp: 2.68458047391116, kd: 0.0878062236782011}
      stance_ankle: {kp: 34.45346512058644, kd: 0.4739924316238444}
      swing_ankle: {kp: 6.681225373954582, kd: 0.4270160306301717}
      hip_adduction: {kp: 15.557030143856402, kd: 1.116813475661661}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15385632116898826, phi_a_st: 0.10341167238159567, dphi_b: -0.1605374133034448, dphi_k_st: 0.07530612981458247, dphi_k_sw: 0.09419805757108418, dphi_a_st: -0.0668299539338421, bias: -0.2195228725333709}
      inter_leg: {phi_t_st: 0.17893804698719526, phi_il: 0.08588100272005872, phi_k_st: 0.025194466080553667, phi_k_sw: -0.06855428616495447, phi_a_st: 0.02895739618242115, dphi_il: -0.22699313458225667, bias: 0.721822539526491}
      stance_knee: {phi_k_st: -0.11635401221546166, dphi_k_st: 0.025509824625221094, bias: 0.12615721587514053}
      swing_knee: {phi_k_sw: 0.10965009893428902, dphi_k_sw: -0.05852196402185445, bias: -0.06301297178477067}
      stance_ankle: {phi_b: -0.006500860474644991, phi_k_st: -0.06866769212442793, phi_a_st: 0.16830863764792395, phi_a_sw: 0.15281582920810471, dphi_t_st: 0.020744942869085337, dphi_il: 0.06627061796188896, dphi_k_st: -0.1650177081097655, dphi_a_st: -0.013727913479116814, dphi_a_sw: 0.036082757991679565, bias: -0.40282988075543985}
      swing_ankle: {phi_a_sw: -0.05307304912955506, dphi_a_sw: 0.02123275429110609, bias: -0.05291037028204225}
      hip_adduction: {phi_a_st: 0.05088623971806968, dphi_a_st: 0.036355965490025184, phi_roll: -0.02670447795376953, phi_yaw: -0.07778427160173992, phi_add: 0.10090299981536524, dphi_roll: 0.2735254493126966, dphi_yaw: 0.0509712199254445, dphi_add: 0.04352277630074135, bias: 0.1551701594413593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.1347068274771897, stance_knee: 1.0034386899378813, swing_knee: 1.0559814064922313, stance_ankle: 0.9648631000071871, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.8368496813821, kd: 1.1067787076219864}
      inter_leg: {kp: 28.020161849996114, kd: 0.2519623312487574}
      stance_knee: {kp: 39.63967143401343, kd: 1.287566431489585}
      swing_knee: {kp: 2.6748296209109728, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.679741380738231, kd: 0.4444050784540477}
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
      upper_body: {phi_b: 0.12615899713731266, phi_a_st: 0.060375225811650814, dphi_b: -0.11585754170661933, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.0866817961048585, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.15246560395933784, phi_il: 0.053043672713408645, phi_k_st: 0.03377995803108643, phi_k_sw: -0.0773882332724935, phi_a_st: 0.02447047467562471, dphi_il: -0.24465003634189147, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.007877205612189964, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.0764129814020275, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.17120030850602558, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.04391936175343184, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.050384563136699284, bias: -0.03627169304533335}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.06504661747842035, phi_roll: -0.015875991441306612, phi_yaw: -0.06821076977408778, phi_add: 0.05630244727349569, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.04952287973470605, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9567795059305274, inter_leg: 1.1328099645969958, stance_knee: 0.9888647742990387, swing_knee: 1.047326039303902, stance_ankle: 0.9892012352636085, swing_ankle: 0.9904214395094115, hip_adduction: 0.9957144407492095}
    pd_gains:
      upper_body: {kp: 36.84769647145466, kd: 1.0922802114359753}
      inter_leg: {kp: 28.033762346143472, kd: 0.2691126355485064}
      stance_knee: {kp: 39.62367096140664, kd: 1.2703273230134124}
      swing_knee: {kp: 2.7091148621802725, kd: 0.07751207714564118}
      stance_ankle: {kp: 34.43387197527407, kd: 0.4342945323416785}
      swing_ankle: {kp: 6.699316519703925, kd: 0.48813473671876717}
      hip_adduction: {kp: 15.618784534225783, kd: 1.0955172658908785}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1509283047884014, phi_a_st: 0.08251583403764742, dphi_b: -0.15570319311278277, dphi_k_st: 0.07178943412378519, dphi_k_sw: 0.09118668114485752, dphi_a_st: -0.07862735849761149, bias: -0.2357669052518336}
      inter_leg: {phi_t_st: 0.1795339984125476, phi_il: 0.05752594192979531, phi_k_st: 0.01886558596097938, phi_k_sw: -0.07204290926709088, phi_a_st: 0.02774406867393662, dphi_il: -0.2348124174336638, bias: 0.7106515264781703}
      stance_knee: {phi_k_st: -0.12806362542652017, dphi_k_st: 0.021394406584089296, bias: 0.11744232657614477}
      swing_knee: {phi_k_sw: 0.09464951612298547, dphi_k_sw: -0.023817727158134152, bias: -0.08510131890453235}
      stance_ankle: {phi_b: -0.03827833662419622, phi_k_st: -0.0617508813500988, phi_a_st: 0.15506829068408312, phi_a_sw: 0.131777460271606, dphi_t_st: 0.046236312419020056, dphi_il: 0.06599202163728984, dphi_k_st: -0.16291533805191016, dphi_a_st: -0.013710997136521422, dphi_a_sw: 0.034061964561579526, bias: -0.4062290156742812}
      swing_ankle: {phi_a_sw: -0.043957326121404544, dphi_a_sw: 0.04407686186874866, bias: -0.006650892889154726}
      hip_adduction: {phi_a_st: 0.0896617898124307, dphi_a_st: 0.05503534120026972, phi_roll: -0.02702342170306386, phi_yaw: -0.08163625505092535, phi_add: 0.0952228095657005, dphi_roll: 0.29722092358767527, dphi_yaw: 0.049276332942149045, dphi_add: 0.03226499258411723, bias: 0.1732089693576149}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9385239933145305, inter_leg: 1.147283118709466, stance_knee: 1.001118210168324, swing_knee: 1.0475782340289224, stance_ankle: 1.0197875454622423, swing_ankle: 0.9687391204255102, hip_adduction: 1.0022765262234203}
    pd_gains:
      upper_body: {kp: 36.85362826566445, kd: 1.1121631384167587}
      inter_leg: {kp: 28.07062606335657, kd: 0.24103068385773332}
      stance_knee: {kp: 39.63099809268591, kd: 1.264405250095334}
      swing_knee: {kp: 2.7222190731229214, kd: 0.07095905709142852}
      stance_ankle: {kp: 34.451189899060026, kd: 0.4590436097426106}
      swing_ankle: {kp: 6.681133078471379, kd: 0.45911623647724714}
      hip_adduction: {kp: 15.623145785219593, kd: 1.1042961816471815}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1484902444393921, phi_a_st: 0.058657805978913145, dphi_b: -0.1118072515013003, dphi_k_st: 0.08374764584765834, dphi_k_sw: 0.09995395366733217, dphi_a_st: -0.08352346116756788, bias: -0.2372259595094274}
      inter_leg: {phi_t_st: 0.1450920799027801, phi_il: 0.07423420793332554, phi_k_st: 0.03156046086103478, phi_k_sw: -0.05147011822654814, phi_a_st: 0.026974041856503046, dphi_il: -0.24226429658548918, bias: 0.7107393525210243}
      stance_knee: {phi_k_st: -0.1174850960060735, dphi_k_st: 0.028771445613286914, bias: 0.14354430045204794}
      swing_knee: {phi_k_sw: 0.09820045849307067, dphi_k_sw: -0.03680719392582774, bias: -0.08899930638748785}
      stance_ankle: {phi_b: -0.0051689248912995985, phi_k_st: -0.0691418855249623, phi_a_st: 0.17180407716386814, phi_a_sw: 0.1462697029700541, dphi_t_st: 0.01281509391402301, dphi_il: 0.07547302991390813, dphi_k_st: -0.160714095663197, dphi_a_st: 0.02229278886868878, dphi_a_sw: 0.03600731962740699, bias: -0.41891919332745803}
      swing_ankle: {phi_a_sw: -0.10158202649600792, dphi_a_sw: 0.05327932231688351, bias: -0.024697022441664846}
      hip_adduction: {phi_a_st: 0.0705454175883223, dphi_a_st: 0.11977962012812525, phi_roll: -0.023790709602192366, phi_yaw: -0.08946386628376658, phi_add: 0.05872049170956408, dphi_roll: 0.2944600727013166, dphi_yaw: 0.05504350962689251, dphi_add: 0.06639781638651246, bias: 0.14390083213955163}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396754215180599, inter_leg: 1.124997643630861, stance_knee: 0.9858665191380394, swing_knee: 1.0477053767927875, stance_ankle: 0.988480136417699, swing_ankle: 0.974567173508791, hip_adduction: 1.0322702512544628}
    pd_gains:
      upper_body: {kp: 36.82458553278355, kd: 1.0903900133098023}
      inter_leg: {kp: 28.073133720654436, kd: 0.26796791520494595}
      stance_knee: {kp: 39.61795949493368, kd: 1.267927558127343}
      swing_knee: {kp: 2.6900924869177363, kd: 0.08213205516358107}
      stance_ankle: {kp: 34.462181358411414, kd: 0.44719321249037497}
      swing_ankle: {kp: 6.678101919204877, kd: 0.4385745077274018}
      hip_adduction: {kp: 15.558045904643686, kd: 1.111245333806202}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13807935102920615, phi_a_st: 0.08348207279086135, dphi_b: -0.11721171648216283, dphi_k_st: 0.07105330759521734, dphi_k_sw: 0.09745509055708676, dphi_a_st: -0.07976297134509709, bias: -0.20911497751708374}
      inter_leg: {phi_t_st: 0.13179188875533038, phi_il: 0.06427829894257485, phi_k_st: 0.018654776669553983, phi_k_sw: -0.05843709712767793, phi_a_st: 0.007779933121732693, dphi_il: -0.2346330371060746, bias: 0.7005810192107692}
      stance_knee: {phi_k_st: -0.12275615522297169, dphi_k_st: 0.005239661693975316, bias: 0.12402037413528147}
      swing_knee: {phi_k_sw: 0.08515426179569381, dphi_k_sw: -0.053133019205102605, bias: -0.10987006519720205}
      stance_ankle: {phi_b: 0.005256707326761759, phi_k_st: -0.05659398903467802, phi_a_st: 0.16311557503797647, phi_a_sw: 0.13572321508441335, dphi_t_st: 0.031017330639490793, dphi_il: 0.06178362585641924, dphi_k_st: -0.18529258632506598, dphi_a_st: -0.021741771191150037, dphi_a_sw: 0.05705462125696364, bias: -0.4196943429493351}
      swing_ankle: {phi_a_sw: -0.050361636404725324, dphi_a_sw: 0.044144864986052045, bias: -0.031804319907329404}
      hip_adduction: {phi_a_st: 0.07446149178410974, dphi_a_st: 0.036825469554732586, phi_roll: -0.03417656607700098, phi_yaw: -0.08121653404269495, phi_add: 0.11057507404382057, dphi_roll: 0.3023628979349583, dphi_yaw: 0.05837739720787381, dphi_add: 0.046376372056039096, bias: 0.17271615295337778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9608994535698013, inter_leg: 1.1313864842624581, stance_knee: 0.9993496432390188, swing_knee: 1.0597717166115084, stance_ankle: 1.0095763415182324, swing_ankle: 0.9872101376505418, hip_adduction: 1.0733573555548115}
    pd_gains:
      upper_body: {kp: 36.8547985903461, kd: 1.0918721084869492}
      inter_leg: {kp: 28.074831715997743, kd: 0.24513163310952957}
      stance_knee: {kp: 39.61354778401791, kd: 1.2886734196787375}
      swing_knee: {kp: 2.683322821211873, kd: 0.06821502422969863}
      stance_ankle: {kp: 34.418472032788316, kd: 0.46765732359442247}
      swing_ankle: {kp: 6.706179497038683, kd: 0.44309302121906863}
      hip_adduction: {kp: 15.565251977871393, kd: 1.0882325291309616}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.16169821955404043, phi_a_st: 0.09827918282050728, dphi_b: -0.1136787752202801, dphi_k_st: 0.07018245400050885, dphi_k_sw: 0.0994990120118059, dphi_a_st: -0.08027557890500338, bias: -0.22995482817098387}
      inter_leg: {phi_t_st: 0.17375839633959744, phi_il: 0.0686421527313047, phi_k_st: 0.034415751502319694, phi_k_sw: -0.06817346340867668, phi_a_st: 0.007622023348360319, dphi_il: -0.2529624601325051, bias: 0.7234172767244585}
      stance_knee: {phi_k_st: -0.1398483690721933, dphi_k_st: 0.07418428591299119, bias: 0.12573036377351968}
      swing_knee: {phi_k_sw: 0.0877031410387574, dphi_k_sw: -0.06868337838714642, bias: -0.06783230279421419}
      stance_ankle: {phi_b: -0.004024698322720118, phi_k_st: -0.04948051908457451, phi_a_st: 0.14525251112805662, phi_a_sw: 0.15545579848917312, dphi_t_st: 0.05702604101735588, dphi_il: 0.058190210985803265, dphi_k_st: -0.15249674741327565, dphi_a_st: 0.008303850570858614, dphi_a_sw: 0.05069396004408236, bias: -0.4077334090150601}
      swing_ankle: {phi_a_sw: -0.0841887705840529, dphi_a_sw: 0.0703419094948972, bias: -0.03521911497642429}
      hip_adduction: {phi_a_st: 0.06382845969644027, dphi_a_st: 0.060798974040449545, phi_roll: -0.03828452969043695, phi_yaw: -0.0899865895217764, phi_add: 0.10881201368925664, dphi_roll: 0.3010672470627274, dphi_yaw: 0.07155306778835147, dphi_add: 0.06520172195593972, bias: 0.16327682047132208}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9736399316979806, inter_leg: 1.1193769925367512, stance_knee: 0.9790358750332931, swing_knee: 1.0582411563968424, stance_ankle: 0.9637138321353279, swing_ankle: 0.99598832930513, hip_adduction: 1.0314317151502932}
    pd_gains:
      upper_body: {kp: 36.84355435102718, kd: 1.075515435440329}
      inter_leg: {kp: 28.039544949274656, kd: 0.2430122591552067}
      stance_knee: {kp: 39.65302538561149, kd: 1.26271171512087}
      swing_knee: {kp: 2.686652864837284, kd: 0.07701094638392982}
      stance_ankle: {kp: 34.44437758507703, kd: 0.4395331212668452}
      swing_ankle: {kp: 6.683871455280592, kd: 0.44059376942419975}
      hip_adduction: {kp: 15.6211863712663, kd: 1.0883467565598144}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14220812977140604, phi_a_st: 0.08051594349232218, dphi_b: -0.1611544780671728, dphi_k_st: 0.07978429520164183, dphi_k_sw: 0.10759611411841374, dphi_a_st: -0.0736286662961372, bias: -0.24371253837188628}
      inter_leg: {phi_t_st: 0.15669493382502875, phi_il: 0.083216449954356, phi_k_st: 0.0033253210260677795, phi_k_sw: -0.0590414539776945, phi_a_st: -0.015439962202125812, dphi_il: -0.28506978414912776, bias: 0.7186056276134445}
      stance_knee: {phi_k_st: -0.12774147452624202, dphi_k_st: 0.03172388732179697, bias: 0.11719210880696881}
      swing_knee: {phi_k_sw: 0.09424657393301866, dphi_k_sw: -0.06774231968802528, bias: -0.08975597355270853}
      stance_ankle: {phi_b: -0.012272048060887258, phi_k_st: -0.06914598200851144, phi_a_st: 0.16323412402254428, phi_a_sw: 0.14510860977186169, dphi_t_st: 0.04232511020288847, dphi_il: 0.0736568534929101, dphi_k_st: -0.1627730208522032, dphi_a_st: -0.012388716927267273, dphi_a_sw: 0.05758788342936996, bias: -0.4221127672619564}
      swing_ankle: {phi_a_sw: -0.04096584376533395, dphi_a_sw: 0.05501366666154046, bias: -0.03213570377190229}
      hip_adduction: {phi_a_st: 0.06089826177464272, dphi_a_st: 0.04569120548873794, phi_roll: -0.018411256615784407, phi_yaw: -0.06601871200850258, phi_add: 0.09011896740638435, dphi_roll: 0.2627466716568506, dphi_yaw: 0.0508883231125943, dphi_add: 0.01947729714347128, bias: 0.15163314713999487}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8972650300814633, inter_leg: 1.117760573346378, stance_knee: 0.9814170219931814, swing_knee: 1.0549379146129383, stance_ankle: 0.9993508752160024, swing_ankle: 0.9843786036079497, hip_adduction: 1.0115111317813759}
    pd_gains:
      upper_body: {kp: 36.83958228352024, kd: 1.0814118953058374}
      inter_leg: {kp: 28.09388886048118, kd: 0.260661276099493}
      stance_knee: {kp: 39.653646166896, kd: 1.2697801995626037}
      swing_knee: {kp: 2.6875600223140097, kd: 0.07152110297261213}
      stance_ankle: {kp: 34.457729576261066, kd: 0.4229679718327273}
      swing_ankle: {kp: 6.686653013435394, kd: 0.44405940184166603}
      hip_adduction: {kp: 15.5732476204279, kd: 1.0642103141398165}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13936699289986387, phi_a_st: 0.08941139515562006, dphi_b: -0.10437140732120101, dphi_k_st: 0.08247538043925044, dphi_k_sw: 0.08644720966872382, dphi_a_st: -0.06842754656506214, bias: -0.25234818912433216}
      inter_leg: {phi_t_st: 0.174309260145443, phi_il: 0.08358631097292653, phi_k_st: 0.021302655758227956, phi_k_sw: -0.0722975033717717, phi_a_st: -0.014704371562904637, dphi_il: -0.28585984904095735, bias: 0.7202796594153168}
      stance_knee: {phi_k_st: -0.13242281939226203, dphi_k_st: 0.051527938573590365, bias: 0.1140997581576485}
      swing_knee: {phi_k_sw: 0.0871656590622476, dphi_k_sw: -0.052259125949384665, bias: -0.0930743011226038}
      stance_ankle: {phi_b: -0.04158553731148537, phi_k_st: -0.043710517380582445, phi_a_st: 0.19188188652054256, phi_a_sw: 0.14739204135274123, dphi_t_st: 0.06526173317396278, dphi_il: 0.051105402956190885, dphi_k_st: -0.16816954495571929, dphi_a_st: -0.016858744262548166, dphi_a_sw: 0.07154131225872784, bias: -0.41655493427032025}
      swing_ankle: {phi_a_sw: -0.03826349044303185, dphi_a_sw: 0.032541288436009674, bias: -0.030950776668713043}
      hip_adduction: {phi_a_st: 0.032405613477672846, dphi_a_st: 0.07325747337779608, phi_roll: -0.008984220893700148, phi_yaw: -0.058962031712587425, phi_add: 0.10203439403682811, dphi_roll: 0.2616019747081203, dphi_yaw: 0.06563281091107794, dphi_add: 0.05918844991442956, bias: 0.15219731579598367}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9209913425110406, inter_leg: 1.1019621899460774, stance_knee: 1.003046106136944, swing_knee: 1.0491345058805963, stance_ankle: 0.9980829673591921, swing_ankle: 0.9767725553703304, hip_adduction: 1.0122669042538015}
    pd_gains:
      upper_body: {kp: 36.84920099425816, kd: 1.0667867278527003}
      inter_leg: {kp: 28.076950138325973, kd: 0.2519398281864831}
      stance_knee: {kp: 39.607425815227266, kd: 1.287089348154943}
      swing_knee: {kp: 2.6932379316569266, kd: 0.06996977324674375}
      stance_ankle: {kp: 34.45631544721232, kd: 0.4627055733306766}
      swing_ankle: {kp: 6.683797109765207, kd: 0.4095410339989534}
      hip_adduction: {kp: 15.562264745380162, kd: 1.1161089508111337}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15870324618806847, phi_a_st: 0.10437703832817419, dphi_b: -0.10837842874686547, dphi_k_st: 0.08305786105343138, dphi_k_sw: 0.1076918502925862, dphi_a_st: -0.0850134080343357, bias: -0.22646556229749165}
      inter_leg: {phi_t_st: 0.17253518196733655, phi_il: 0.04280857495651701, phi_k_st: 0.03386435496435565, phi_k_sw: -0.07159732909008477, phi_a_st: 0.017731971486912575, dphi_il: -0.2512372328922143, bias: 0.7342284810429359}
      stance_knee: {phi_k_st: -0.12236491073852501, dphi_k_st: 0.07268951298564522, bias: 0.1329610869895559}
      swing_knee: {phi_k_sw: 0.08065861735969121, dphi_k_sw: -0.07066503886251416, bias: -0.06456671266500666}
      stance_ankle: {phi_b: -0.01122814102094734, phi_k_st: -0.0632139204645927, phi_a_st: 0.16200318078988635, phi_a_sw: 0.13344194138292056, dphi_t_st: 0.027251184685950405, dphi_il: 0.060312889805226144, dphi_k_st: -0.17392179591252985, dphi_a_st: -0.0030551071171602807, dphi_a_sw: 0.04043697620529312, bias: -0.39902497097559364}
      swing_ankle: {phi_a_sw: -0.045839968067586515, dphi_a_sw: 0.061366965675791064, bias: -0.04706890453489096}
      hip_adduction: {phi_a_st: 0.08552150214620374, dphi_a_st: 0.06919064821392773, phi_roll: 0.0034654053185541518, phi_yaw: -0.09735401923528662, phi_add: 0.05104576941497022, dphi_roll: 0.3011192950668781, dphi_yaw: 0.05506729687036626, dphi_add: 0.04688490744294463, bias: 0.157787847534166}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9020251757801213, inter_leg: 1.1084587408312974, stance_knee: 0.9815881469097814, swing_knee: 1.0669944065501742, stance_ankle: 0.9987716130057315, swing_ankle: 0.9832356179776993, hip_adduction: 1.0235996100443714}
    pd_gains:
      upper_body: {kp: 36.84912405006768, kd: 1.07541674446074}
      inter_leg: {kp: 28.070270601798985, kd: 0.24806896437231396}
      stance_knee: {kp: 39.65141120546281, kd: 1.2731048479632525}
      swing_knee: {kp: 2.6901876320446747, kd: 0.0786131327164966}
      stance_ankle: {kp: 34.4539270671457, kd: 0.4652842471296156}
      swing_ankle: {kp: 6.689505230530728, kd: 0.4393476117403993}
      hip_adduction: {kp: 15.58360801512623, kd: 1.1112246769932006}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.143849535088048, phi_a_st: 0.09811258599170902, dphi_b: -0.10288443840698029, dphi_k_st: 0.08498241778912675, dphi_k_sw: 0.10337723108864072, dphi_a_st: -0.0725809657152768, bias: -0.21039514236908893}
      inter_leg: {phi_t_st: 0.17794559734907406, phi_il: 0.0843414772345148, phi_k_st: 0.009284058580554064, phi_k_sw: -0.07235553112543135, phi_a_st: -0.012643110173744188, dphi_il: -0.28219951642733543, bias: 0.7144039006747861}
      stance_knee: {phi_k_st: -0.14421522367901024, dphi_k_st: 0.03739949008432594, bias: 0.13444196800185537}
      swing_knee: {phi_k_sw: 0.08949724378792162, dphi_k_sw: -0.05558862782658586, bias: -0.09936347118690979}
      stance_ankle: {phi_b: -0.03273264197476389, phi_k_st: -0.058418139273656924, phi_a_st: 0.1772331620609618, phi_a_sw: 0.13831907107820407, dphi_t_st: 0.06862598674107391, dphi_il: 0.051746835497186214, dphi_k_st: -0.17177605565981344, dphi_a_st: 0.011008973046004362, dphi_a_sw: 0.06050392920247256, bias: -0.4190366751324908}
      swing_ankle: {phi_a_sw: -0.1022873310740483, dphi_a_sw: 0.05996763906473662, bias: -0.03488338550727155}
      hip_adduction: {phi_a_st: 0.025654588631938865, dphi_a_st: 0.08321398078995329, phi_roll: -0.002920362537220781, phi_yaw: -0.05275052005198524, phi_add: 0.0973822086741496, dphi_roll: 0.2659612496145332, dphi_yaw: 0.05123039691947902, dphi_add: 0.014761704989783889, bias: 0.1621703862258642}

winners:
  {}
winner_tournament_mean:
  {}
checksum: 68bcf8067a8d5d8a
