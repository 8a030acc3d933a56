lrwalk_checkpoint: 1
config_hash: 906b25616ffd4258
config_file_hash: ec8156e167f0b0f7
run_seed: 2
stage: 0
stage_generation: 249
generation: 249
evaluations: 37350
generation_rows: 249
stage_started: true
elite_fitness: [7.875179166400466, 7.8622918974767755, 8.108090165424185, 8.099442630885862, 28.22480677716426, 37.50310865699991, 35.66926484054658, 22.244512015690354, 39.9121033362454, 46.286272595297895, 39.88531530350518, 41.52373614132058, 42.92567209467121, 42.48871503992758, 40.5009161237737, 41.50565526513586, 41.057887178468576, 41.41643730936317, 41.80932881505955, 42.36544869519364, 41.04725429601565, 41.318195176213536, 40.351092649558524, 42.57156419223448, 42.15434467305652, 42.23940065408509, 43.30854739733311, 44.41014590295457, 43.802998610052626, 44.43536003125949, 44.56637800258753, 45.21456819631853, 44.26730482040064, 44.41062975275463, 44.20978915446962, 44.99299220944665, 45.42373460770479, 44.94355900535527, 45.680436647004626, 45.03004766849222, 46.81135579153081, 45.445604653451, 45.687687487250734, 45.814738643728695, 46.541305882118486, 45.45176608235582, 46.06611923453151, 45.648868775321326, 46.333089661570355, 45.140175431641744, 45.23833954479999, 47.45639174438652, 47.59649824965245, 47.40568070612878, 47.70980977696285, 47.88194355958678, 48.54102187800468, 49.247776454161134, 47.9545487610362, 48.03747077195212, 48.065643928799744, 49.21156540241944, 47.70743065613538, 48.64233118906434, 50.1716507020339, 49.01284517063573, 49.49080751686042, 50.18256896712195, 50.51270329106654, 49.343520746505924, 50.95079908578899, 50.7186671699467, 51.875182512074474, 51.514832513436254, 50.417778491242125, 52.03070246422, 50.39329374700529, 52.731412749615735, 50.851880592852055, 50.91342394963955, 50.895450913016, 52.358276596034656, 51.85729522611732, 53.1633448268564, 52.71759058716658, 51.18872761053546, 51.911783576830196, 52.429292137862724, 52.990180804332574, 53.7749021290375, 55.12687991634083, 55.30483057499505, 56.54739296438289, 56.7301197423728, 54.931040475575244, 55.3601496061924, 56.733825738273154, 56.53792042082997, 56.951071617101675, 58.407340742045676, 56.5385310667507, 57.59589359266862, 59.26565834257118, 58.48166590942508, 56.67797073058375, 57.73110654272565, 58.555324408133046, 58.830132457791656, 59.03592658104727, 59.531739385045846, 57.94529730093119, 58.00522158058862, 59.92229331517707, 59.323646079391416, 58.73621638313602, 60.79852329907668, 60.62667543175506, 60.619713174863584, 60.06961139832499, 60.27990759870678, 60.026274768812165, 60.65512539111689, 60.55072174824484, 60.67332520005266, 59.75400486591749, 62.2599540236996, 61.28789429133692, 60.92444311440981, 61.1777319580071, 61.58809669169572, 60.465625854075, 63.0352318840567, 61.48972577663263, 58.590644088397276, 61.17191616858412, 61.12758133184632, 61.50890054696408, 60.9204530763487, 62.41138377255924, 63.688887370978414, 61.42164854153403, 59.77257831972916, 60.60461671075501, 61.86704595266317, 62.601653871049116, 60.89009599073476, 63.09432864378374, 62.27372426793691, 61.70775563580933, 62.7495105702289, 62.8054839848417, 63.05188209816181, 61.86700356649097, 61.82621020763951, 62.457629317927854, 63.01568628457384, 63.217590822757, 62.87486385316921, 62.70676591728403, 62.86993435230259, 60.93900188652276, 61.64721434934165, 61.324629351884376, 63.50356950107758, 62.25742706351672, 62.51894922677782, 62.631409382426625, 63.74286234500303, 63.02270158930189, 63.340520188479175, 62.42926905295728, 63.99633985690176, 63.41561259006372, 62.25610860902167, 62.89375352374413, 62.750375390689996, 64.84049736824815, 63.556164084376526, 62.09904681467526, 63.584626907842946, 62.48830484212458, 62.63895238668091, 63.738829522863234, 63.01364700227448, 62.91693879913378, 62.7757858921462, 63.116233975292516, 63.9955709922666, 63.55290524218732, 65.12134967692351, 64.41109581622509, 63.56763965691022, 63.29255461182569, 63.7731328706001, 66.15054359326287, 63.88931428160562, 65.1478569163127, 63.21048007197198, 63.97159210056179, 63.613982558113186, 64.22818871860346, 64.5609485801821, 65.55326556612921, 63.41286294632795, 63.21972569525591, 63.862423433930914, 64.24433106222915, 64.72835819035112, 64.37480774112973, 63.954712090324385, 64.72136557442865, 66.193940512126, 65.89286798024379, 65.14070040310177, 64.21175702294897, 64.21274619275, 66.13045084332143, 64.9926274548642, 65.97723252105466, 64.24730676754525, 63.94633833163807, 63.51052035062108, 64.22372838107043, 64.55058702594549, 63.26818538242187, 64.31713581660571, 65.21224546066206, 64.98343013848613, 66.09062414144866, 66.22166308806588, 65.21268644274947, 66.30232102038738, 66.75816383804408, 67.04628353283593, 66.28990524029582, 68.82104744048792, 67.63011259911998, 67.736664925871, 65.8308475171106, 64.4115045044219, 64.74103106185706, 66.85066870118357, 65.96534618212867, 67.58490330751214, 66.5838027314177, 65.729996595543, 66.79296898490274, 66.71304725683002, 66.12556864498984]
previous_elite_fitness: []
elite_generation: [199, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248]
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
    learning_rates: {upper_body: 0.963295123815184, inter_leg: 1.140258520330505, stance_knee: 0.9777675181056606, swing_knee: 1.0456696837056498, stance_ankle: 0.9664558041209373, swing_ankle: 0.98699842407594, hip_adduction: 1.0341176444453786}
    pd_gains:
      upper_body: {kp: 36.855084836870475, kd: 1.0973063398698288}
      inter_leg: {kp: 28.067989908612084, kd: 0.2772549486706408}
      stance_knee: {kp: 39.61448700170906, kd: 1.2622374857442147}
      swing_knee: {kp: 2.7043354138204068, kd: 0.07683193553651028}
      stance_ankle: {kp: 34.43011957215404, kd: 0.46612702191771205}
      swing_ankle: {kp: 6.683710968928312, kd: 0.42337011421644755}
      hip_adduction: {kp: 15.588209222497188, kd: 1.0998695586248908}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14266853645434174, phi_a_st: 0.09657864245184516, dphi_b: -0.16341538139927822, dphi_k_st: 0.08513837281619464, dphi_k_sw: 0.12192151483610436, dphi_a_st: -0.061454625406489445, bias: -0.22112510373118602}
      inter_leg: {phi_t_st: 0.15356894797836423, phi_il: 0.07955075911677281, phi_k_st: 0.01266903311068846, phi_k_sw: -0.04679261595399393, phi_a_st: 0.031223871700582967, dphi_il: -0.24420266520086203, bias: 0.6992433071303188}
      stance_knee: {phi_k_st: -0.13876744506011202, dphi_k_st: 0.016153248468741076, bias: 0.12446201759459423}
      swing_knee: {phi_k_sw: 0.0978769496945647, dphi_k_sw: -0.0219707859446086, bias: -0.07470300882013484}
      stance_ankle: {phi_b: 0.005549014539078319, phi_k_st: -0.05196090321021834, phi_a_st: 0.15889322818319004, phi_a_sw: 0.14171358238696372, dphi_t_st: 0.05524188826421488, dphi_il: 0.060195977626286964, dphi_k_st: -0.18407514222922214, dphi_a_st: 0.020829847971041027, dphi_a_sw: 0.0582217048661314, bias: -0.3922708247718087}
      swing_ankle: {phi_a_sw: -0.0803632778028216, dphi_a_sw: 0.0275196156603381, bias: -0.005069342642985555}
      hip_adduction: {phi_a_st: 0.06505319717033377, dphi_a_st: 0.05071881557036687, phi_roll: -0.028477121401852087, phi_yaw: -0.08300810572787745, phi_add: 0.08763796769814026, dphi_roll: 0.2985366162815868, dphi_yaw: 0.06778956511454232, dphi_add: 0.032708503487978206, bias: 0.17488223783966794}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9359603597566122, inter_leg: 1.1457462093969126, stance_knee: 0.982477067154759, swing_knee: 1.0498292190033687, stance_ankle: 0.9928745006900298, swing_ankle: 0.9955495331011134, hip_adduction: 1.0714767184321246}
    pd_gains:
      upper_body: {kp: 36.83740104204579, kd: 1.0904178107984592}
      inter_leg: {kp: 28.077243912696243, kd: 0.2560599934237146}
      stance_knee: {kp: 39.597794595126395, kd: 1.2693782586099642}
      swing_knee: {kp: 2.6681812172296744, kd: 0.07442092481504774}
      stance_ankle: {kp: 34.429872409019296, kd: 0.4171937919297951}
      swing_ankle: {kp: 6.665312265881206, kd: 0.44163781065295316}
      hip_adduction: {kp: 15.619810443383248, kd: 1.0770356746826215}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1319880913610425, phi_a_st: 0.07281706110283277, dphi_b: -0.14593092062460752, dphi_k_st: 0.07377701779459762, dphi_k_sw: 0.1023924598359743, dphi_a_st: -0.0791417841562985, bias: -0.2281011684724804}
      inter_leg: {phi_t_st: 0.1504893944274283, phi_il: 0.06289489255719288, phi_k_st: 0.013181266468703812, phi_k_sw: -0.06925412840523508, phi_a_st: 0.03137921264213655, dphi_il: -0.2508704707173181, bias: 0.7118234158808501}
      stance_knee: {phi_k_st: -0.13843001521418732, dphi_k_st: 0.019896542658408675, bias: 0.12661628265025535}
      swing_knee: {phi_k_sw: 0.09661215570745309, dphi_k_sw: -0.05248436046317318, bias: -0.1278761868479467}
      stance_ankle: {phi_b: -0.028098309464190348, phi_k_st: -0.07784492870474312, phi_a_st: 0.17006046590893975, phi_a_sw: 0.14355955098416456, dphi_t_st: 0.051205684398766264, dphi_il: 0.08762401658379765, dphi_k_st: -0.16532598993445816, dphi_a_st: -0.01148241648236344, dphi_a_sw: 0.04093752164321862, bias: -0.40774908326114845}
      swing_ankle: {phi_a_sw: -0.10382313183633485, dphi_a_sw: 0.02055772961506986, bias: -0.020895859557945297}
      hip_adduction: {phi_a_st: 0.07127388550435772, dphi_a_st: 0.04362889568459817, phi_roll: -0.012206075540711738, phi_yaw: -0.09790494131655698, phi_add: 0.11215356392982688, dphi_roll: 0.3250157943307841, dphi_yaw: 0.06490864216106662, dphi_add: 0.06503175658750987, bias: 0.16459909390780442}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9042079671086977, inter_leg: 1.1194790315378922, stance_knee: 0.9908857551186757, swing_knee: 1.0353954188321848, stance_ankle: 0.9935715938520961, swing_ankle: 0.9845926426174788, hip_adduction: 1.0006242565324788}
    pd_gains:
      upper_body: {kp: 36.84263373510655, kd: 1.0789710034207742}
      inter_leg: {kp: 28.088740958132696, kd: 0.24743181061557493}
      stance_knee: {kp: 39.59275574994655, kd: 1.2760899701408799}
      swing_knee: {kp: 2.6927483843022983, kd: 0.07022883858803247}
      stance_ankle: {kp: 34.41294939572039, kd: 0.43463276306398524}
      swing_ankle: {kp: 6.680871519744072, kd: 0.4367187986333147}
      hip_adduction: {kp: 15.557978989928417, kd: 1.0936456513804478}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1306990359582778, phi_a_st: 0.08947018048434849, dphi_b: -0.12055586157483676, dphi_k_st: 0.0547558532191864, dphi_k_sw: 0.10231706529504567, dphi_a_st: -0.06347785124852995, bias: -0.2220485885243504}
      inter_leg: {phi_t_st: 0.14260217107463655, phi_il: 0.07419597472230761, phi_k_st: -0.0036595514993785563, phi_k_sw: -0.0858180165180351, phi_a_st: 0.02217503163514103, dphi_il: -0.24755344611639016, bias: 0.7212575019272812}
      stance_knee: {phi_k_st: -0.11682375752320387, dphi_k_st: 0.07084154539227287, bias: 0.10724336945332055}
      swing_knee: {phi_k_sw: 0.11289074187915844, dphi_k_sw: -0.05959310745988834, bias: -0.09033123722905712}
      stance_ankle: {phi_b: -0.0385768005692497, phi_k_st: -0.06227890697097334, phi_a_st: 0.1581616396614971, phi_a_sw: 0.13071448122202212, dphi_t_st: 0.06054786679103185, dphi_il: 0.0637698147631814, dphi_k_st: -0.1492728026769231, dphi_a_st: -0.015536560240092683, dphi_a_sw: 0.05362257461333178, bias: -0.4158766671372235}
      swing_ankle: {phi_a_sw: -0.08716325071888771, dphi_a_sw: 0.05986244325071597, bias: -0.01524411645020631}
      hip_adduction: {phi_a_st: 0.06535621057876272, dphi_a_st: 0.038406996701078534, phi_roll: -0.005702399975053835, phi_yaw: -0.09082338233974616, phi_add: 0.12475981336846739, dphi_roll: 0.30520393543924046, dphi_yaw: 0.06897269889109872, dphi_add: 0.05705606086921172, bias: 0.17013829870325856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9188998351015193, inter_leg: 1.1230356985080843, stance_knee: 1.003320191334578, swing_knee: 1.0605361272993554, stance_ankle: 1.021820666297145, swing_ankle: 0.9712142629110846, hip_adduction: 0.9911483787382646}
    pd_gains:
      upper_body: {kp: 36.84797784469549, kd: 1.0899526993083006}
      inter_leg: {kp: 28.061542297706463, kd: 0.2385565125789072}
      stance_knee: {kp: 39.6404012846796, kd: 1.2817109998599272}
      swing_knee: {kp: 2.6713101710338836, kd: 0.08513311578755513}
      stance_ankle: {kp: 34.42716639151627, kd: 0.4478721726799953}
      swing_ankle: {kp: 6.662589226407635, kd: 0.4299814922284658}
      hip_adduction: {kp: 15.56672500005804, kd: 1.119207841025531}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13725843921467668, phi_a_st: 0.07875768588781883, dphi_b: -0.1198928334503598, dphi_k_st: 0.0778919009865503, dphi_k_sw: 0.10996272768773946, dphi_a_st: -0.06755124387103809, bias: -0.23358826196326607}
      inter_leg: {phi_t_st: 0.15921926950693172, phi_il: 0.050017493516384404, phi_k_st: 0.0061422391980344776, phi_k_sw: -0.03853497500076345, phi_a_st: 0.005557016284697309, dphi_il: -0.2588824868696873, bias: 0.7286701543853182}
      stance_knee: {phi_k_st: -0.144351083705345, dphi_k_st: 0.06798977016193236, bias: 0.11157175793678026}
      swing_knee: {phi_k_sw: 0.07728224976300935, dphi_k_sw: -0.07627088786227015, bias: -0.13039074432065934}
      stance_ankle: {phi_b: -0.017651439168473095, phi_k_st: -0.059163494524344405, phi_a_st: 0.16099540044379979, phi_a_sw: 0.15112001784762646, dphi_t_st: 0.0335263556102033, dphi_il: 0.06945352630619328, dphi_k_st: -0.15913052237209677, dphi_a_st: -0.009214026082489913, dphi_a_sw: 0.05598172519148096, bias: -0.4008706137426461}
      swing_ankle: {phi_a_sw: -0.03785111826256857, dphi_a_sw: 0.0480931355928825, bias: -0.03231022293585449}
      hip_adduction: {phi_a_st: 0.06382299452823477, dphi_a_st: 0.03370392485413841, phi_roll: -0.02946676264249569, phi_yaw: -0.09568654602925424, phi_add: 0.02771732267598588, dphi_roll: 0.2713290123934485, dphi_yaw: 0.035197502584693105, dphi_add: 0.07211695624120482, bias: 0.14001964921964818}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9366137183681525, inter_leg: 1.1395840722580917, stance_knee: 0.9993628064954523, swing_knee: 1.029460672616832, stance_ankle: 1.0125163609031897, swing_ankle: 0.9827817483670758, hip_adduction: 0.9996622188466959}
    pd_gains:
      upper_body: {kp: 36.85973493894754, kd: 1.1027821298449982}
      inter_leg: {kp: 28.015542962828615, kd: 0.2704767701692906}
      stance_knee: {kp: 39.59762479556711, kd: 1.2617465102950585}
      swing_knee: {kp: 2.6773418876921915, kd: 0.06841619674939409}
      stance_ankle: {kp: 34.38583814131206, kd: 0.4511614669692335}
      swing_ankle: {kp: 6.669775706835138, kd: 0.44781345112281745}
      hip_adduction: {kp: 15.567622648421988, kd: 1.0913511657693424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1394802491213631, phi_a_st: 0.07417333699519156, dphi_b: -0.11574004214849062, dphi_k_st: 0.04719325086106781, dphi_k_sw: 0.10302729561436823, dphi_a_st: -0.09016054827689753, bias: -0.21876071859413634}
      inter_leg: {phi_t_st: 0.15931607739615583, phi_il: 0.058510719531977194, phi_k_st: 0.02766806763729642, phi_k_sw: -0.0508251875668205, phi_a_st: 0.029709734569232146, dphi_il: -0.2537911258100127, bias: 0.7022013302102983}
      stance_knee: {phi_k_st: -0.1400454554940804, dphi_k_st: 0.02930351839726237, bias: 0.13650838915783362}
      swing_knee: {phi_k_sw: 0.0836803633187743, dphi_k_sw: -0.014000070699542136, bias: -0.12823362408427588}
      stance_ankle: {phi_b: -0.012468969685207639, phi_k_st: -0.051919737961085066, phi_a_st: 0.17844011918131833, phi_a_sw: 0.11498830837734086, dphi_t_st: 0.023294621217661123, dphi_il: 0.05928599123986897, dphi_k_st: -0.15907276809089724, dphi_a_st: 0.013720866327117286, dphi_a_sw: 0.047392861944436225, bias: -0.41236808514752643}
      swing_ankle: {phi_a_sw: -0.0541478323782503, dphi_a_sw: 0.053942358835299326, bias: -0.034066234916275154}
      hip_adduction: {phi_a_st: 0.07490666080049616, dphi_a_st: 0.06484133002149278, phi_roll: -0.011778437821295179, phi_yaw: -0.07092049483985655, phi_add: 0.05022272973001588, dphi_roll: 0.26891130406113495, dphi_yaw: 0.06029757030887102, dphi_add: 0.06520698147384371, bias: 0.16717894352452198}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933037492366239, inter_leg: 1.1336021412282151, stance_knee: 1.011936224403842, swing_knee: 1.0698638125689615, stance_ankle: 1.0187847669145573, swing_ankle: 0.9776879651030728, hip_adduction: 0.9818475973683949}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.1110748763188558}
      inter_leg: {kp: 28.014615698374822, kd: 0.2429377882072778}
      stance_knee: {kp: 39.60726946005684, kd: 1.2913030160916787}
      swing_knee: {kp: 2.671306230590047, kd: 0.09443743124109633}
      stance_ankle: {kp: 34.43017414448465, kd: 0.45574631842663715}
      swing_ankle: {kp: 6.655386268313722, kd: 0.44742050892188967}
      hip_adduction: {kp: 15.567642374262597, kd: 1.0757087037037296}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11997979619991996, phi_a_st: 0.0719426782652183, dphi_b: -0.11201616727273507, dphi_k_st: 0.07956561265432117, dphi_k_sw: 0.10275480793725113, dphi_a_st: -0.0846020169062725, bias: -0.24164742431922975}
      inter_leg: {phi_t_st: 0.1521647219370129, phi_il: 0.05399359151683373, phi_k_st: 0.04121342769182732, phi_k_sw: -0.04726873757987096, phi_a_st: 0.0011176326944509155, dphi_il: -0.25784921774019304, bias: 0.7295852928956391}
      stance_knee: {phi_k_st: -0.13558402810265147, dphi_k_st: 0.026496834556219172, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.08399586973248842, dphi_k_sw: -0.016961213111797758, bias: -0.0747954638317522}
      stance_ankle: {phi_b: -0.027531534425909814, phi_k_st: -0.06270478680685487, phi_a_st: 0.1591322620474556, phi_a_sw: 0.1465800874871076, dphi_t_st: 0.039173160819920456, dphi_il: 0.09733043661643156, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.038035603838016435, bias: -0.39864864447950515}
      swing_ankle: {phi_a_sw: -0.04364321862512688, dphi_a_sw: 0.04621240866294045, bias: -0.03420140314443777}
      hip_adduction: {phi_a_st: 0.06189494030412914, dphi_a_st: 0.04950299874472304, phi_roll: -0.0410520469055189, phi_yaw: -0.09864118875267829, phi_add: 0.09432794009120289, dphi_roll: 0.28118284001341737, dphi_yaw: 0.038700182265437796, dphi_add: 0.06147709543426458, bias: 0.14783279115838227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9323207535450849, inter_leg: 1.1429103148935384, stance_knee: 0.9587752456994088, swing_knee: 1.0320055954406464, stance_ankle: 0.9808242561961934, swing_ankle: 0.9841793354531951, hip_adduction: 0.9921502189885432}
    pd_gains:
      upper_body: {kp: 36.857002062268315, kd: 1.10992066863195}
      inter_leg: {kp: 28.01977704796737, kd: 0.2555119800039059}
      stance_knee: {kp: 39.59466727947547, kd: 1.2639722531644957}
      swing_knee: {kp: 2.6913007076341944, kd: 0.0725902405513267}
      stance_ankle: {kp: 34.38537562316332, kd: 0.47045759011603117}
      swing_ankle: {kp: 6.699239117454559, kd: 0.44721455198629967}
      hip_adduction: {kp: 15.57409997012178, kd: 1.0872042369304387}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13140281854963456, phi_a_st: 0.06505698644952349, dphi_b: -0.11610748280276592, dphi_k_st: 0.0635463871284706, dphi_k_sw: 0.09340293897169254, dphi_a_st: -0.06759451169210871, bias: -0.21593535104638373}
      inter_leg: {phi_t_st: 0.15135564708588045, phi_il: 0.06782915623879246, phi_k_st: 0.0060705730018105345, phi_k_sw: -0.045096313849888166, phi_a_st: 0.013218536393173056, dphi_il: -0.24498339462677543, bias: 0.7065961095641811}
      stance_knee: {phi_k_st: -0.13443986129206958, dphi_k_st: 0.06098906464286436, bias: 0.1370297026620015}
      swing_knee: {phi_k_sw: 0.08900204277642623, dphi_k_sw: -0.06734824271977372, bias: -0.1208295882052934}
      stance_ankle: {phi_b: -0.01761436038894989, phi_k_st: -0.05521530837864529, phi_a_st: 0.14119093167843852, phi_a_sw: 0.10861982647847569, dphi_t_st: 0.018688077529080818, dphi_il: 0.0674847792652548, dphi_k_st: -0.17207001682393164, dphi_a_st: 0.0030873863873930544, dphi_a_sw: 0.04668585003998656, bias: -0.40330926716389626}
      swing_ankle: {phi_a_sw: -0.10151362948659773, dphi_a_sw: 0.06752589177623051, bias: -0.041415352110387986}
      hip_adduction: {phi_a_st: 0.07942622041647827, dphi_a_st: 0.040213590489264865, phi_roll: -0.02391658276051204, phi_yaw: -0.08755341426682661, phi_add: 0.09019391298283569, dphi_roll: 0.27904921784296105, dphi_yaw: 0.06770979499331352, dphi_add: 0.06633060944094658, bias: 0.17095255725558273}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.140899472722509, stance_knee: 1.0034386899378813, swing_knee: 1.0533777739500834, stance_ankle: 1.0141374002945216, swing_ankle: 0.9768390015874884, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.103160975915329}
      inter_leg: {kp: 28.020161849996114, kd: 0.25815330188347846}
      stance_knee: {kp: 39.59163541555501, kd: 1.2832084967567912}
      swing_knee: {kp: 2.683837321990836, kd: 0.07326378908375955}
      stance_ankle: {kp: 34.394100581100325, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.674207482988135, kd: 0.44931804862597285}
      hip_adduction: {kp: 15.57043498221149, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13557523498228885, phi_a_st: 0.07560079685786386, dphi_b: -0.12481712324241878, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.09702548184006551, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.13108494576263469, phi_il: 0.0586388005829532, phi_k_st: 0.03464034277837244, phi_k_sw: -0.03569346209701401, phi_a_st: 0.02218281029516826, dphi_il: -0.235257624100736, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.13403450602082376}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.018731135258876774, bias: -0.12791810526081981}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05898895628318631, phi_a_st: 0.16691182256594303, phi_a_sw: 0.14328837196418512, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.16010433130884122, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.040741925911637174, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.05331982898100244, dphi_a_sw: 0.050384563136699284, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.07338993527210999, dphi_a_st: 0.055663798871901926, phi_roll: -0.03470309161143094, phi_yaw: -0.09645509498792605, phi_add: 0.038982541154307035, dphi_roll: 0.2728570519121487, dphi_yaw: 0.051463857398215185, dphi_add: 0.059632571537896466, bias: 0.1651732416329889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9099990634842798, inter_leg: 1.1419123452068478, stance_knee: 1.0014119423518348, swing_knee: 1.026831611210315, stance_ankle: 1.0189206693549586, swing_ankle: 1.0013645203776353, hip_adduction: 0.9946534602617337}
    pd_gains:
      upper_body: {kp: 36.85711595440787, kd: 1.0643583526920994}
      inter_leg: {kp: 28.031135572687827, kd: 0.2570626365521514}
      stance_knee: {kp: 39.60468106478758, kd: 1.2735724363883454}
      swing_knee: {kp: 2.6849565813720853, kd: 0.07071052171187463}
      stance_ankle: {kp: 34.44515316819103, kd: 0.4475552071364014}
      swing_ankle: {kp: 6.6849597909955705, kd: 0.44054437493616994}
      hip_adduction: {kp: 15.57324032841854, kd: 1.0960797539725764}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13167950845596396, phi_a_st: 0.07252058267040373, dphi_b: -0.1317626422399552, dphi_k_st: 0.053292503853653354, dphi_k_sw: 0.10988154145067723, dphi_a_st: -0.10658608053096044, bias: -0.20525497382361305}
      inter_leg: {phi_t_st: 0.13697054051584906, phi_il: 0.058648558217758134, phi_k_st: 0.013707498091700757, phi_k_sw: -0.04443477304355433, phi_a_st: 0.02053707220322513, dphi_il: -0.2584915506003995, bias: 0.7171064778282884}
      stance_knee: {phi_k_st: -0.14176582700574675, dphi_k_st: 0.029921027419068685, bias: 0.12946390246665335}
      swing_knee: {phi_k_sw: 0.08756590216751195, dphi_k_sw: -0.00973922249786639, bias: -0.11305621790763884}
      stance_ankle: {phi_b: -0.015639350678128987, phi_k_st: -0.04629733611683919, phi_a_st: 0.16184317006775045, phi_a_sw: 0.12026247499430696, dphi_t_st: 0.019732783510754838, dphi_il: 0.06788670686199903, dphi_k_st: -0.153278839130729, dphi_a_st: 0.019963862947025696, dphi_a_sw: 0.04616625855306991, bias: -0.39903114502076675}
      swing_ankle: {phi_a_sw: -0.043969306219886914, dphi_a_sw: 0.05364408574440886, bias: -0.04047460105672804}
      hip_adduction: {phi_a_st: 0.06821158819579243, dphi_a_st: 0.062178992498671634, phi_roll: -0.016037440375139763, phi_yaw: -0.07367270441385718, phi_add: 0.04323095257923623, dphi_roll: 0.3005016081495964, dphi_yaw: 0.0522871018171103, dphi_add: 0.07108141869727364, bias: 0.16104494592783525}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9243323149074822, inter_leg: 1.1347096262681706, stance_knee: 1.0123134953090436, swing_knee: 1.0787554640851826, stance_ankle: 1.0041290621172547, swing_ankle: 0.9652858723547941, hip_adduction: 1.0040561007535833}
    pd_gains:
      upper_body: {kp: 36.85343346092646, kd: 1.0988535588790904}
      inter_leg: {kp: 28.089446611494292, kd: 0.24612178806704554}
      stance_knee: {kp: 39.65719261564646, kd: 1.2665291577707796}
      swing_knee: {kp: 2.6775823642359207, kd: 0.08490144713930174}
      stance_ankle: {kp: 34.43648825101427, kd: 0.43887091146697654}
      swing_ankle: {kp: 6.6804208341657345, kd: 0.41219863971448406}
      hip_adduction: {kp: 15.557407077066866, kd: 1.0616916190979384}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12277933397769972, phi_a_st: 0.09437827495959342, dphi_b: -0.14551982578107292, dphi_k_st: 0.0741994337676238, dphi_k_sw: 0.07999983678553366, dphi_a_st: -0.06582563597910243, bias: -0.24277281114519278}
      inter_leg: {phi_t_st: 0.1425759427654653, phi_il: 0.08291946006251119, phi_k_st: 0.021559681358835594, phi_k_sw: -0.068851307323793, phi_a_st: 0.02706094575121136, dphi_il: -0.2535742986770542, bias: 0.727649666695747}
      stance_knee: {phi_k_st: -0.12682108315350255, dphi_k_st: 0.028519751898970165, bias: 0.11926915922291725}
      swing_knee: {phi_k_sw: 0.09718050293528538, dphi_k_sw: -0.047198037232259134, bias: -0.14082924387093426}
      stance_ankle: {phi_b: -0.027544600620144015, phi_k_st: -0.03252759543491897, phi_a_st: 0.16147563139079593, phi_a_sw: 0.14373353504208208, dphi_t_st: 0.03263641486118529, dphi_il: 0.06471138511981739, dphi_k_st: -0.17926885881774135, dphi_a_st: -0.02011778149090108, dphi_a_sw: 0.0453530661572317, bias: -0.4134374987736009}
      swing_ankle: {phi_a_sw: -0.033712249477926046, dphi_a_sw: 0.03422768455690938, bias: -0.012891920547823964}
      hip_adduction: {phi_a_st: 0.06286621576946154, dphi_a_st: 0.039032797006100246, phi_roll: -0.038041286695134624, phi_yaw: -0.08645254890743691, phi_add: 0.10760864429129252, dphi_roll: 0.2744245421599819, dphi_yaw: 0.04889422956722438, dphi_add: 0.04727449067120014, bias: 0.1875694023025637}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9212342582970322, inter_leg: 1.123555397437797, stance_knee: 0.9977869797057289, swing_knee: 1.046734416728873, stance_ankle: 0.9701166464774879, swing_ankle: 0.9727760252407981, hip_adduction: 1.0080893457068978}
    pd_gains:
      upper_body: {kp: 36.83390882746397, kd: 1.0780559848047409}
      inter_leg: {kp: 28.078363346672983, kd: 0.25486176593807885}
      stance_knee: {kp: 39.634569334657904, kd: 1.2648694566326548}
      swing_knee: {kp: 2.684887368565084, kd: 0.07839963619822757}
      stance_ankle: {kp: 34.408186831711056, kd: 0.4474049421090748}
      swing_ankle: {kp: 6.685683112368617, kd: 0.4256379152637636}
      hip_adduction: {kp: 15.553232651550683, kd: 1.1095806178929681}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11738371046633231, phi_a_st: 0.08889417849179503, dphi_b: -0.12043489921791324, dphi_k_st: 0.059256959614515936, dphi_k_sw: 0.0975274779716564, dphi_a_st: -0.05927566747826309, bias: -0.2434232080705452}
      inter_leg: {phi_t_st: 0.148556083564568, phi_il: 0.0680837090653718, phi_k_st: 0.028102280073031224, phi_k_sw: -0.07812133764044014, phi_a_st: 0.021401062125299, dphi_il: -0.2464651863074358, bias: 0.7228658393877514}
      stance_knee: {phi_k_st: -0.1236292614934278, dphi_k_st: 0.020685884534176968, bias: 0.10630880011236629}
      swing_knee: {phi_k_sw: 0.10513248006589099, dphi_k_sw: -0.057068369833458504, bias: -0.08881009451514042}
      stance_ankle: {phi_b: -0.024272470252409556, phi_k_st: -0.04123002215846603, phi_a_st: 0.16164087461766724, phi_a_sw: 0.12254189750666489, dphi_t_st: 0.03971046536664409, dphi_il: 0.062031202900024535, dphi_k_st: -0.1527094512287696, dphi_a_st: -0.0022470321915918933, dphi_a_sw: 0.037075706815129984, bias: -0.413127733690771}
      swing_ankle: {phi_a_sw: -0.09157602727602429, dphi_a_sw: 0.05546397074182768, bias: -0.024169578130841928}
      hip_adduction: {phi_a_st: 0.06415567351122804, dphi_a_st: 0.09072610406054848, phi_roll: -0.03200678849684411, phi_yaw: -0.09195310749646875, phi_add: 0.10986470715892804, dphi_roll: 0.29664380039815696, dphi_yaw: 0.0792746402908695, dphi_add: 0.051421021052791255, bias: 0.1720031513046232}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1013077861607636, stance_knee: 1.0026133721241328, swing_knee: 1.0518388502185618, stance_ankle: 0.9684856500530684, swing_ankle: 0.9764764330134008, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.103160975915329}
      inter_leg: {kp: 28.070908663116263, kd: 0.2525146301293766}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.6893224523970107, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.39177159504411, kd: 0.4439135088149514}
      swing_ankle: {kp: 6.680643482730796, kd: 0.41573849211020353}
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
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.05603178487616607, dphi_b: -0.15172383136201611, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09062840520622331, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07544521124631309, phi_a_st: 0.030857673440857162, dphi_il: -0.24291304316825377, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08934383351802494, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.017917121445739915, phi_k_st: -0.04885215680791329, phi_a_st: 0.14244862074536793, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03676397702106543, dphi_il: 0.056455443612224036, dphi_k_st: -0.1567704749121028, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.04743852577716944, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.05284875269699645, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.014670737550546903, phi_yaw: -0.07180293662422144, phi_add: 0.05630244727349569, dphi_roll: 0.28583093241216684, dphi_yaw: 0.06311101089607307, dphi_add: 0.0707880378029742, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9124818448375516, inter_leg: 1.1357515728088485, stance_knee: 1.0049181915041172, swing_knee: 1.0425421110575195, stance_ankle: 1.0253885117882313, swing_ankle: 0.9755316915862733, hip_adduction: 1.040756206081225}
    pd_gains:
      upper_body: {kp: 36.86114622401534, kd: 1.1070790636453818}
      inter_leg: {kp: 28.05518221555635, kd: 0.24336641108651283}
      stance_knee: {kp: 39.61923916822483, kd: 1.266213899170094}
      swing_knee: {kp: 2.6714483605143227, kd: 0.09446804464486376}
      stance_ankle: {kp: 34.44893850479838, kd: 0.45614026111791856}
      swing_ankle: {kp: 6.6844499675921, kd: 0.4455370824068985}
      hip_adduction: {kp: 15.586797463463668, kd: 1.0750075256965848}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11919974834248732, phi_a_st: 0.06932367459017325, dphi_b: -0.10624052238658134, dphi_k_st: 0.068083839690909, dphi_k_sw: 0.10255789063917327, dphi_a_st: -0.05992726574895887, bias: -0.19998533436949073}
      inter_leg: {phi_t_st: 0.12863238211935502, phi_il: 0.055181119614852885, phi_k_st: 0.0501370657970927, phi_k_sw: -0.04476763939624942, phi_a_st: 0.012350075263055076, dphi_il: -0.252085062205328, bias: 0.7266656353371994}
      stance_knee: {phi_k_st: -0.13332689091540492, dphi_k_st: 0.0709800956238597, bias: 0.11429842405225694}
      swing_knee: {phi_k_sw: 0.11110819160152267, dphi_k_sw: -0.07866770859701663, bias: -0.1258190975167983}
      stance_ankle: {phi_b: -0.0057386425831302225, phi_k_st: -0.07808596813563758, phi_a_st: 0.18974498149732075, phi_a_sw: 0.152695542648259, dphi_t_st: 0.03954823257420382, dphi_il: 0.08956565756964764, dphi_k_st: -0.2010358261139654, dphi_a_st: -0.00031941918299659275, dphi_a_sw: 0.05676609588439075, bias: -0.39973344698618346}
      swing_ankle: {phi_a_sw: -0.041869158922672366, dphi_a_sw: 0.028637848160542594, bias: -0.027706819199466073}
      hip_adduction: {phi_a_st: 0.06792252020254384, dphi_a_st: 0.05399105208883056, phi_roll: -0.03876192535424464, phi_yaw: -0.0891667949470166, phi_add: 0.06670744498550109, dphi_roll: 0.3048365349011198, dphi_yaw: 0.058845512153766454, dphi_add: 0.06607035527302246, bias: 0.16962769267530856}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9271746280789116, inter_leg: 1.13378784632497, stance_knee: 0.9926775116407309, swing_knee: 1.0523645015641776, stance_ankle: 1.0023483240400568, swing_ankle: 0.9731035360430823, hip_adduction: 1.0343302404234593}
    pd_gains:
      upper_body: {kp: 36.85064019022061, kd: 1.097218989817441}
      inter_leg: {kp: 28.080425405840085, kd: 0.2518003062528672}
      stance_knee: {kp: 39.59730322155937, kd: 1.2607054041721448}
      swing_knee: {kp: 2.6812255386627837, kd: 0.06458190697070929}
      stance_ankle: {kp: 34.42312038764718, kd: 0.47457829154890807}
      swing_ankle: {kp: 6.6974760053712155, kd: 0.4353347881437332}
      hip_adduction: {kp: 15.57844306562765, kd: 1.1038376068804634}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12222191001574866, phi_a_st: 0.08111683411242067, dphi_b: -0.12250809422086244, dphi_k_st: 0.08397151797350043, dphi_k_sw: 0.09413896749797569, dphi_a_st: -0.06975142535293612, bias: -0.21605859552064544}
      inter_leg: {phi_t_st: 0.15806178624462602, phi_il: 0.08179979935235408, phi_k_st: 0.009526308483468254, phi_k_sw: -0.06481149545051179, phi_a_st: -0.005696543788569168, dphi_il: -0.24287716050505617, bias: 0.7267570400475488}
      stance_knee: {phi_k_st: -0.1010049700932716, dphi_k_st: 0.06347407823943338, bias: 0.11273861109214511}
      swing_knee: {phi_k_sw: 0.0887094450846584, dphi_k_sw: -0.06320991233740914, bias: -0.1312580805619989}
      stance_ankle: {phi_b: -0.01850762885846692, phi_k_st: -0.040331184968355444, phi_a_st: 0.15716298003777884, phi_a_sw: 0.11226346310532748, dphi_t_st: 0.04578894515032784, dphi_il: 0.062503781380397, dphi_k_st: -0.14935361138025588, dphi_a_st: -0.016014709778418484, dphi_a_sw: 0.047330940339266665, bias: -0.41392741549231804}
      swing_ankle: {phi_a_sw: -0.04248974918233026, dphi_a_sw: 0.020770759341887914, bias: -0.03702063286943481}
      hip_adduction: {phi_a_st: 0.06752561075710432, dphi_a_st: 0.07373763354093783, phi_roll: -0.01233781135105694, phi_yaw: -0.10217635879190566, phi_add: 0.09463955986872774, dphi_roll: 0.2964958950746613, dphi_yaw: 0.06991890143623633, dphi_add: 0.030022191574547816, bias: 0.17393342375701693}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.920310403408009, inter_leg: 1.1354219641736167, stance_knee: 0.9835919583768665, swing_knee: 1.048466525073061, stance_ankle: 1.011512099848286, swing_ankle: 0.9684083599355279, hip_adduction: 1.0083353386777263}
    pd_gains:
      upper_body: {kp: 36.85897435661416, kd: 1.0687921821843853}
      inter_leg: {kp: 28.08408074544675, kd: 0.2459644222944531}
      stance_knee: {kp: 39.61986117680622, kd: 1.295319069976142}
      swing_knee: {kp: 2.6949393069729486, kd: 0.09165391210988906}
      stance_ankle: {kp: 34.4232874048711, kd: 0.4717372942719185}
      swing_ankle: {kp: 6.684583536549605, kd: 0.44695180277113256}
      hip_adduction: {kp: 15.566561593748911, kd: 1.080298911708009}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14338795116214587, phi_a_st: 0.04971307464553106, dphi_b: -0.14693286237984082, dphi_k_st: 0.0659238303836741, dphi_k_sw: 0.1007292515996585, dphi_a_st: -0.06647775394783723, bias: -0.23328765548058716}
      inter_leg: {phi_t_st: 0.14280504372109445, phi_il: 0.06840018475579267, phi_k_st: -0.00044733581962949024, phi_k_sw: -0.06949060639609522, phi_a_st: 0.018014620545574137, dphi_il: -0.24566912337799546, bias: 0.7246537019114956}
      stance_knee: {phi_k_st: -0.1288627762138122, dphi_k_st: 0.0014721225992676682, bias: 0.1136593686774533}
      swing_knee: {phi_k_sw: 0.09043181151833622, dphi_k_sw: -0.053265582358048416, bias: -0.09329237743129931}
      stance_ankle: {phi_b: -0.038672098490312036, phi_k_st: -0.036803149303902216, phi_a_st: 0.14380479789422257, phi_a_sw: 0.1154513989680186, dphi_t_st: 0.04627674394327113, dphi_il: 0.07403067809055652, dphi_k_st: -0.16384797097430548, dphi_a_st: 0.00023749496805410605, dphi_a_sw: 0.04542114848787141, bias: -0.400657432349724}
      swing_ankle: {phi_a_sw: -0.04687245842813902, dphi_a_sw: 0.030905922771714642, bias: -0.034757081651265925}
      hip_adduction: {phi_a_st: 0.06901781773428257, dphi_a_st: 0.03796842979154898, phi_roll: -0.004681924919895015, phi_yaw: -0.07308829764605171, phi_add: 0.06667418778055995, dphi_roll: 0.2862723888933708, dphi_yaw: 0.058964847365823525, dphi_add: 0.07335450722841949, bias: 0.1692554821281656}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.1223233437166722, stance_knee: 0.9843223852860874, swing_knee: 1.04782405389603, stance_ankle: 0.9947509430316298, swing_ankle: 0.9812713865952244, hip_adduction: 1.0201087682423504}
    pd_gains:
      upper_body: {kp: 36.829624418622345, kd: 1.0717806353509962}
      inter_leg: {kp: 28.085493889748044, kd: 0.27179125244410346}
      stance_knee: {kp: 39.62508609367178, kd: 1.295040256946789}
      swing_knee: {kp: 2.6823957389930855, kd: 0.07795988155456168}
      stance_ankle: {kp: 34.439470423245346, kd: 0.45039372397242855}
      swing_ankle: {kp: 6.680426564479195, kd: 0.4331282018966745}
      hip_adduction: {kp: 15.56131177034165, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14844714150568114, phi_a_st: 0.08889479298125477, dphi_b: -0.1423723536956066, dphi_k_st: 0.10216455548261674, dphi_k_sw: 0.0902390451762791, dphi_a_st: -0.07556700858527697, bias: -0.24337600932665487}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.06289051015375217, phi_k_st: 0.0072515223721328044, phi_k_sw: -0.05801712521893133, phi_a_st: 0.008369854269617555, dphi_il: -0.24865646651106077, bias: 0.7292014591067117}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.0648581116995295, bias: 0.13771186735114427}
      swing_knee: {phi_k_sw: 0.10588116697831973, dphi_k_sw: -0.08432728279941937, bias: -0.11017137046188362}
      stance_ankle: {phi_b: -0.027611443383551818, phi_k_st: -0.059345220493866375, phi_a_st: 0.1954105469570285, phi_a_sw: 0.12813830337884294, dphi_t_st: 0.037703703210430144, dphi_il: 0.0643595182910165, dphi_k_st: -0.1502120577780246, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.05328506838801928, bias: -0.4073595032491413}
      swing_ankle: {phi_a_sw: -0.11493351139732057, dphi_a_sw: 0.0375610175048107, bias: -0.02185153965337306}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.12223256812915029, phi_roll: -0.0007121917062652932, phi_yaw: -0.09121516412689065, phi_add: 0.10846801463756274, dphi_roll: 0.31973427819188655, dphi_yaw: 0.06972399661707372, dphi_add: 0.06684901516432568, bias: 0.1768619695672815}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9592515358884214, inter_leg: 1.1594555505774211, stance_knee: 0.9933045189804703, swing_knee: 1.0690520654688735, stance_ankle: 0.9843664638273921, swing_ankle: 0.9801611785482202, hip_adduction: 0.9929039428992538}
    pd_gains:
      upper_body: {kp: 36.85729018565775, kd: 1.113040882119978}
      inter_leg: {kp: 28.096552946313576, kd: 0.3159478987090207}
      stance_knee: {kp: 39.66280545822994, kd: 1.2785309316824636}
      swing_knee: {kp: 2.731663937016833, kd: 0.09546255076473775}
      stance_ankle: {kp: 34.43617266591969, kd: 0.43034517095686947}
      swing_ankle: {kp: 6.705810907457394, kd: 0.41864645737586226}
      hip_adduction: {kp: 15.568618761873289, kd: 1.0542223930398318}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15174148195803805, phi_a_st: 0.08508067312922013, dphi_b: -0.15252636237404893, dphi_k_st: 0.07070569705643663, dphi_k_sw: 0.0870593248246877, dphi_a_st: -0.06354630469007412, bias: -0.24761291592905024}
      inter_leg: {phi_t_st: 0.13612393724121322, phi_il: 0.08351938676977592, phi_k_st: 0.015984017062669754, phi_k_sw: -0.07076514570458724, phi_a_st: 0.024966492647718688, dphi_il: -0.25753410274002536, bias: 0.743788604522746}
      stance_knee: {phi_k_st: -0.11318749148317296, dphi_k_st: 0.02874135889475892, bias: 0.08766621385525705}
      swing_knee: {phi_k_sw: 0.09504883207614173, dphi_k_sw: -0.04822933874903808, bias: -0.11491875249929125}
      stance_ankle: {phi_b: -0.02515835798827869, phi_k_st: -0.053713951172898386, phi_a_st: 0.17051941683235197, phi_a_sw: 0.14489553691232904, dphi_t_st: 0.032747373832673, dphi_il: 0.072933075026956, dphi_k_st: -0.16118368607037245, dphi_a_st: -0.009122236014986197, dphi_a_sw: 0.024188380548275608, bias: -0.39982197428718436}
      swing_ankle: {phi_a_sw: -0.028698470025096817, dphi_a_sw: 0.02559865707721593, bias: -0.003271152214273483}
      hip_adduction: {phi_a_st: 0.05828086669968492, dphi_a_st: 0.042897787969715134, phi_roll: -0.02306379367843999, phi_yaw: -0.07830390382835627, phi_add: 0.10084011365331348, dphi_roll: 0.26207398831149975, dphi_yaw: 0.04663675972908213, dphi_add: 0.042582314888226495, bias: 0.1857011751286449}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9612585070995362, inter_leg: 1.1233243737090202, stance_knee: 1.0008429609595375, swing_knee: 1.0688213045539867, stance_ankle: 0.9744385309150022, swing_ankle: 0.9574682519182203, hip_adduction: 1.0118069741787536}
    pd_gains:
      upper_body: {kp: 36.84778107321859, kd: 1.0978833610919843}
      inter_leg: {kp: 28.08661541990877, kd: 0.27243205413956384}
      stance_knee: {kp: 39.655424118632226, kd: 1.2809414187913342}
      swing_knee: {kp: 2.7229921551102176, kd: 0.07804809512039683}
      stance_ankle: {kp: 34.4310053572751, kd: 0.4083003913170954}
      swing_ankle: {kp: 6.711808454185339, kd: 0.4150331648246329}
      hip_adduction: {kp: 15.561199911676232, kd: 1.0753301418142514}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15851313861721772, phi_a_st: 0.08445129707810521, dphi_b: -0.1477649666268665, dphi_k_st: 0.07481283764851242, dphi_k_sw: 0.08217237236273833, dphi_a_st: -0.07314638749248598, bias: -0.2464507118596138}
      inter_leg: {phi_t_st: 0.136511886852172, phi_il: 0.08775590039472228, phi_k_st: 0.00912180107841797, phi_k_sw: -0.055023469144111395, phi_a_st: 0.01441995703536147, dphi_il: -0.2664639119055681, bias: 0.7281020334372418}
      stance_knee: {phi_k_st: -0.12022443548740683, dphi_k_st: 0.02336438006042584, bias: 0.0801851262844619}
      swing_knee: {phi_k_sw: 0.08663843531051643, dphi_k_sw: -0.04483465768279364, bias: -0.09522933527141461}
      stance_ankle: {phi_b: -0.03251276169818766, phi_k_st: -0.04597298897911283, phi_a_st: 0.17204513800458737, phi_a_sw: 0.12766846777715707, dphi_t_st: 0.04659808247813198, dphi_il: 0.07141226924808307, dphi_k_st: -0.16567676720415397, dphi_a_st: -0.02443432130928403, dphi_a_sw: 0.028863619816294293, bias: -0.4021465537547835}
      swing_ankle: {phi_a_sw: -0.0450573227595285, dphi_a_sw: 0.02898501661370169, bias: -0.011874717847977313}
      hip_adduction: {phi_a_st: 0.05552756729383062, dphi_a_st: 0.033755235162466625, phi_roll: -0.029348893317509818, phi_yaw: -0.08944710452986483, phi_add: 0.11247147424966714, dphi_roll: 0.267622364272203, dphi_yaw: 0.055898412213242765, dphi_add: 0.06512039630277813, bias: 0.18278014946948293}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304364197087993, inter_leg: 1.1223233437166722, stance_knee: 1.0084971959686901, swing_knee: 1.04782405389603, stance_ankle: 1.0158177312420238, swing_ankle: 0.9741296237442898, hip_adduction: 0.9910411132549759}
    pd_gains:
      upper_body: {kp: 36.829624418622345, kd: 1.0717806353509962}
      inter_leg: {kp: 28.091112390424147, kd: 0.22711626747849165}
      stance_knee: {kp: 39.62508609367178, kd: 1.295040256946789}
      swing_knee: {kp: 2.6735904882766897, kd: 0.08274812043484232}
      stance_ankle: {kp: 34.390250408145846, kd: 0.453963120228915}
      swing_ankle: {kp: 6.690570402805901, kd: 0.45193083346470664}
      hip_adduction: {kp: 15.608934450904759, kd: 1.103538953315003}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1540601338888071, phi_a_st: 0.07096647073853593, dphi_b: -0.12270490190447261, dphi_k_st: 0.07106850771316801, dphi_k_sw: 0.0967694717601918, dphi_a_st: -0.07556700858527697, bias: -0.21294680639867228}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.06289051015375217, phi_k_st: 0.0416352718250084, phi_k_sw: -0.0499041236482223, phi_a_st: 0.013926572983670407, dphi_il: -0.2489214268124876, bias: 0.7046450199126444}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: -0.0007587907555541779, bias: 0.13046609259443817}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.07583307457508964, bias: -0.08278221336313434}
      stance_ankle: {phi_b: -0.012511653006845001, phi_k_st: -0.08017291145864941, phi_a_st: 0.1954105469570285, phi_a_sw: 0.12813830337884294, dphi_t_st: 0.018563934395043002, dphi_il: 0.056455443612224036, dphi_k_st: -0.1566661959228551, dphi_a_st: -0.008606465905670407, dphi_a_sw: 0.05048796662657802, bias: -0.3945356188988979}
      swing_ankle: {phi_a_sw: -0.0448445532630075, dphi_a_sw: 0.0375610175048107, bias: -0.02185153965337306}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.044440830400097366, phi_roll: -0.0007121917062652932, phi_yaw: -0.09391793200861825, phi_add: 0.06905487279950806, dphi_roll: 0.30748449484975504, dphi_yaw: 0.06972399661707372, dphi_add: 0.06684901516432568, bias: 0.14844416201801405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9080284555526952, inter_leg: 1.129942668095253, stance_knee: 1.03377771101119, swing_knee: 1.0533495039835148, stance_ankle: 0.97358854461531, swing_ankle: 0.9830406032402246, hip_adduction: 1.0403942879002697}
    pd_gains:
      upper_body: {kp: 36.839450272243546, kd: 1.0941780851068843}
      inter_leg: {kp: 28.048716681028253, kd: 0.29793394359708214}
      stance_knee: {kp: 39.61210797266216, kd: 1.2749380937775574}
      swing_knee: {kp: 2.713088990839514, kd: 0.085787379897792}
      stance_ankle: {kp: 34.4326485330789, kd: 0.43233249462278583}
      swing_ankle: {kp: 6.700552543185796, kd: 0.42635086465908095}
      hip_adduction: {kp: 15.563579196378356, kd: 1.0555593445820806}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15515593313420775, phi_a_st: 0.08446064851595414, dphi_b: -0.15012992888602816, dphi_k_st: 0.07200196723091817, dphi_k_sw: 0.08943005751840885, dphi_a_st: -0.07071807236054016, bias: -0.2435106597056965}
      inter_leg: {phi_t_st: 0.1353584541885026, phi_il: 0.04987966553908312, phi_k_st: 0.016406874378691674, phi_k_sw: -0.048684578861144086, phi_a_st: 0.029102272246019377, dphi_il: -0.23234754551235773, bias: 0.7269824195747875}
      stance_knee: {phi_k_st: -0.11081792386920879, dphi_k_st: 0.07173993793789825, bias: 0.12029431297609365}
      swing_knee: {phi_k_sw: 0.09860775046257374, dphi_k_sw: -0.07183930554552195, bias: -0.11873728414485478}
      stance_ankle: {phi_b: -0.005815562185188509, phi_k_st: -0.06147314823773687, phi_a_st: 0.176816627279264, phi_a_sw: 0.14501587605223965, dphi_t_st: 0.04885639981861389, dphi_il: 0.07074225501185354, dphi_k_st: -0.15815332884417613, dphi_a_st: -0.017576757797938013, dphi_a_sw: 0.0395921247837851, bias: -0.40620378382539085}
      swing_ankle: {phi_a_sw: -0.06722352301207504, dphi_a_sw: 0.0007801304532596021, bias: 0.0006842774796545449}
      hip_adduction: {phi_a_st: 0.05625261631267348, dphi_a_st: 0.04025573604539689, phi_roll: -0.03405391067695965, phi_yaw: -0.07896102384064778, phi_add: 0.09878086014938489, dphi_roll: 0.2613815241972609, dphi_yaw: 0.052397773909983666, dphi_add: 0.06249120378159963, bias: 0.17039490987173012}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9286361838092623, inter_leg: 1.1349965386646474, stance_knee: 1.0115670891405968, swing_knee: 1.0246515450427742, stance_ankle: 1.0083708636649975, swing_ankle: 0.9622200995948712, hip_adduction: 1.0055030821312165}
    pd_gains:
      upper_body: {kp: 36.84887084781115, kd: 1.0953978247041882}
      inter_leg: {kp: 28.085797245040762, kd: 0.26486584776048544}
      stance_knee: {kp: 39.589591186709704, kd: 1.2622229265886347}
      swing_knee: {kp: 2.6625619121529005, kd: 0.06855025037082564}
      stance_ankle: {kp: 34.39384313016794, kd: 0.42332676004488534}
      swing_ankle: {kp: 6.671924832403379, kd: 0.45373646361484915}
      hip_adduction: {kp: 15.573094128733139, kd: 1.0638868277212479}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13353252450171924, phi_a_st: 0.08137599182933876, dphi_b: -0.13958351002470804, dphi_k_st: 0.07555446092310604, dphi_k_sw: 0.08605056074394275, dphi_a_st: -0.05466910804637926, bias: -0.23813206503373474}
      inter_leg: {phi_t_st: 0.14968981562818642, phi_il: 0.08397646478810088, phi_k_st: 0.026562107858167823, phi_k_sw: -0.08852243007853147, phi_a_st: 0.019389630420088136, dphi_il: -0.2861470308465804, bias: 0.7317930807349533}
      stance_knee: {phi_k_st: -0.1281001588509578, dphi_k_st: 0.08194516615485473, bias: 0.12334589065773424}
      swing_knee: {phi_k_sw: 0.07306648589450455, dphi_k_sw: -0.05071060244998357, bias: -0.12555288127497882}
      stance_ankle: {phi_b: -0.045724248808287925, phi_k_st: -0.03397538134393711, phi_a_st: 0.15479710492795093, phi_a_sw: 0.130783355554029, dphi_t_st: 0.02919794679648934, dphi_il: 0.056291757867185, dphi_k_st: -0.17556716101272002, dphi_a_st: -0.008551297614811335, dphi_a_sw: 0.0429003511722675, bias: -0.4242473677640831}
      swing_ankle: {phi_a_sw: -0.05042510111889235, dphi_a_sw: 0.03851126849653024, bias: -0.024137638892388066}
      hip_adduction: {phi_a_st: 0.06101870462648805, dphi_a_st: 0.029745448313026356, phi_roll: -0.022883652121762764, phi_yaw: -0.09261546998606468, phi_add: 0.10521246568779619, dphi_roll: 0.2794689634088331, dphi_yaw: 0.06758423690482719, dphi_add: 0.04452655084621064, bias: 0.16881399371167144}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.91840349306643, inter_leg: 1.1426646716330944, stance_knee: 1.0353112974800127, swing_knee: 1.0506967303653698, stance_ankle: 1.0154348654709116, swing_ankle: 1.000931334258374, hip_adduction: 1.045133499761651}
    pd_gains:
      upper_body: {kp: 36.85793120993729, kd: 1.1034421978032354}
      inter_leg: {kp: 28.05580490772199, kd: 0.26309817398035806}
      stance_knee: {kp: 39.61397137334091, kd: 1.255562560346637}
      swing_knee: {kp: 2.6956661484631184, kd: 0.0836440058440001}
      stance_ankle: {kp: 34.43705322372817, kd: 0.4493029724517295}
      swing_ankle: {kp: 6.703341958641445, kd: 0.41839773791550827}
      hip_adduction: {kp: 15.589886152842361, kd: 1.1259105680712578}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1401539208028341, phi_a_st: 0.07241581398718538, dphi_b: -0.12771835048023583, dphi_k_st: 0.03000148965989813, dphi_k_sw: 0.11230424870056849, dphi_a_st: -0.05814702516209598, bias: -0.20970485382622853}
      inter_leg: {phi_t_st: 0.13559452262455193, phi_il: 0.05200792874996558, phi_k_st: -0.002247667867305776, phi_k_sw: -0.04722391046475283, phi_a_st: 0.007814069675843242, dphi_il: -0.24705337603188388, bias: 0.7410316546761718}
      stance_knee: {phi_k_st: -0.1303463027688789, dphi_k_st: 0.08762418487979087, bias: 0.11283532710302092}
      swing_knee: {phi_k_sw: 0.07932345740581057, dphi_k_sw: -0.0629526727151839, bias: -0.1291067944532677}
      stance_ankle: {phi_b: -0.023898332317001485, phi_k_st: -0.06417999985010718, phi_a_st: 0.18278953926046212, phi_a_sw: 0.1440709433982451, dphi_t_st: 0.027476545720361064, dphi_il: 0.07227169459348949, dphi_k_st: -0.1596184281266609, dphi_a_st: -0.010293463454445248, dphi_a_sw: 0.05469553505274438, bias: -0.40899510282756674}
      swing_ankle: {phi_a_sw: -0.059913756107818676, dphi_a_sw: 0.01242044252563546, bias: -0.034709656580209636}
      hip_adduction: {phi_a_st: 0.07480077604378495, dphi_a_st: 0.04979365686252032, phi_roll: -0.03315189033706018, phi_yaw: -0.08713378375127415, phi_add: 0.029699227810331696, dphi_roll: 0.2875138593920276, dphi_yaw: 0.06057822277743909, dphi_add: 0.0693587561875278, bias: 0.1753201958665375}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9292574397511875, inter_leg: 1.1255796220899272, stance_knee: 1.004274334545298, swing_knee: 1.0268681564992532, stance_ankle: 0.9981934351790221, swing_ankle: 0.9889487671776642, hip_adduction: 1.0008658735253066}
    pd_gains:
      upper_body: {kp: 36.82772111878552, kd: 1.0792926803298573}
      inter_leg: {kp: 28.082878639630152, kd: 0.25720551242917905}
      stance_knee: {kp: 39.592130903104426, kd: 1.2731240807568178}
      swing_knee: {kp: 2.6801622495054676, kd: 0.06468387038201576}
      stance_ankle: {kp: 34.414545444981876, kd: 0.41583263312386276}
      swing_ankle: {kp: 6.670123436087044, kd: 0.4213133765686465}
      hip_adduction: {kp: 15.575586657716338, kd: 1.0961599924342513}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13028071201577604, phi_a_st: 0.08918845477636027, dphi_b: -0.1295840560712494, dphi_k_st: 0.06439803713574574, dphi_k_sw: 0.0856307428108718, dphi_a_st: -0.06703723864764913, bias: -0.2398563518854281}
      inter_leg: {phi_t_st: 0.1427394823103315, phi_il: 0.07162069559697253, phi_k_st: 0.005438477196268054, phi_k_sw: -0.07653732046655314, phi_a_st: 0.031206521329709358, dphi_il: -0.2746580635587831, bias: 0.7388579086800757}
      stance_knee: {phi_k_st: -0.10750199287515029, dphi_k_st: 0.0704964846400305, bias: 0.1156441101628677}
      swing_knee: {phi_k_sw: 0.06808702334008662, dphi_k_sw: -0.06233476119879687, bias: -0.1400556483436466}
      stance_ankle: {phi_b: -0.03845614294280165, phi_k_st: -0.03810269661890169, phi_a_st: 0.15334452665201478, phi_a_sw: 0.1303229678385104, dphi_t_st: 0.026794947862745257, dphi_il: 0.05742285562834874, dphi_k_st: -0.1784936492834781, dphi_a_st: -0.009360130018067044, dphi_a_sw: 0.04002372929191842, bias: -0.4260614480209857}
      swing_ankle: {phi_a_sw: -0.05075495980489623, dphi_a_sw: 0.055829915109879134, bias: -0.02369584039390976}
      hip_adduction: {phi_a_st: 0.05675737159479142, dphi_a_st: 0.03923973541994207, phi_roll: -0.022177775569753408, phi_yaw: -0.09335830763336771, phi_add: 0.10516349168000862, dphi_roll: 0.29366424682350967, dphi_yaw: 0.06719000322323516, dphi_add: 0.053705301241751276, bias: 0.18178282068573484}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9235883123241281, inter_leg: 1.1358773276434937, stance_knee: 1.023108117112097, swing_knee: 1.0539445730068102, stance_ankle: 1.0210775914568007, swing_ankle: 0.9980862828017354, hip_adduction: 1.0388106701474331}
    pd_gains:
      upper_body: {kp: 36.84288061094052, kd: 1.0934640375141176}
      inter_leg: {kp: 28.066017294135303, kd: 0.2581770520188805}
      stance_knee: {kp: 39.6005210972072, kd: 1.2646849224556824}
      swing_knee: {kp: 2.6826580130400908, kd: 0.080828707507399}
      stance_ankle: {kp: 34.43436695753154, kd: 0.44864056603012975}
      swing_ankle: {kp: 6.695541204772444, kd: 0.436457885160883}
      hip_adduction: {kp: 15.59514898854963, kd: 1.1114621240156377}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13098026406446028, phi_a_st: 0.07363120844888482, dphi_b: -0.13280214657369432, dphi_k_st: 0.049704184158268064, dphi_k_sw: 0.09963713183123311, dphi_a_st: -0.067165511120008, bias: -0.21742950480558546}
      inter_leg: {phi_t_st: 0.12054614213816167, phi_il: 0.06018424681236756, phi_k_st: 0.015990390946178327, phi_k_sw: -0.06179324423455324, phi_a_st: -0.0019764422437834796, dphi_il: -0.24666758383725948, bias: 0.7116583113449765}
      stance_knee: {phi_k_st: -0.12372758285707246, dphi_k_st: 0.06063554346476313, bias: 0.12413022230529262}
      swing_knee: {phi_k_sw: 0.09266477026737326, dphi_k_sw: -0.07626932694137514, bias: -0.11788799100401574}
      stance_ankle: {phi_b: -0.010690922006737182, phi_k_st: -0.05059856576469596, phi_a_st: 0.1841932408612419, phi_a_sw: 0.1459602409187263, dphi_t_st: 0.0236580027941964, dphi_il: 0.08162139652359883, dphi_k_st: -0.14814016639211003, dphi_a_st: -4.1749660945029606e-05, dphi_a_sw: 0.06499781184599701, bias: -0.4027680904038885}
      swing_ankle: {phi_a_sw: -0.04015552083940751, dphi_a_sw: 0.035760710339690915, bias: -0.013877900149049816}
      hip_adduction: {phi_a_st: 0.07260225220740903, dphi_a_st: 0.06358186489815446, phi_roll: -0.03282582790571143, phi_yaw: -0.090669167604302, phi_add: 0.05097677463665819, dphi_roll: 0.2970158323917855, dphi_yaw: 0.04868716940082434, dphi_add: 0.059654582005286914, bias: 0.16987710529224231}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9632422794404472, inter_leg: 1.123621028923506, stance_knee: 1.0042632856273248, swing_knee: 1.0600523486356421, stance_ankle: 0.9649081277839032, swing_ankle: 0.9647821258816651, hip_adduction: 1.0032969767368956}
    pd_gains:
      upper_body: {kp: 36.859373401768394, kd: 1.0614255347648824}
      inter_leg: {kp: 28.08955884158404, kd: 0.2623959117950554}
      stance_knee: {kp: 39.65271890425862, kd: 1.2704943767879944}
      swing_knee: {kp: 2.7059595453296676, kd: 0.08729212330362494}
      stance_ankle: {kp: 34.397890618846084, kd: 0.40873624334465924}
      swing_ankle: {kp: 6.695711451282, kd: 0.4309299816512249}
      hip_adduction: {kp: 15.572519771870617, kd: 1.0709079309181109}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14405439770634174, phi_a_st: 0.09175962238703816, dphi_b: -0.14721893646687817, dphi_k_st: 0.07845260175009332, dphi_k_sw: 0.08421995969633142, dphi_a_st: -0.05485366736479172, bias: -0.23897901745201117}
      inter_leg: {phi_t_st: 0.13923139859120978, phi_il: 0.07445152910201322, phi_k_st: 0.020657090755531196, phi_k_sw: -0.07477526349553994, phi_a_st: 0.008479979651290772, dphi_il: -0.2474055118339052, bias: 0.7236113118879002}
      stance_knee: {phi_k_st: -0.1390394352030908, dphi_k_st: 0.02178336171388511, bias: 0.11772249082813238}
      swing_knee: {phi_k_sw: 0.07880631046718929, dphi_k_sw: -0.043509712144806326, bias: -0.08993441608782446}
      stance_ankle: {phi_b: -0.04302681695218877, phi_k_st: -0.048096486998550854, phi_a_st: 0.1864907441521515, phi_a_sw: 0.12955698221838952, dphi_t_st: 0.04283970695091135, dphi_il: 0.05866836583172238, dphi_k_st: -0.12968305857556722, dphi_a_st: -0.014411638574821592, dphi_a_sw: 0.04412829953066882, bias: -0.4134992772728109}
      swing_ankle: {phi_a_sw: -0.036523549409993084, dphi_a_sw: 0.03609045057067442, bias: -0.012369284977317265}
      hip_adduction: {phi_a_st: 0.05932974351471886, dphi_a_st: 0.0338480724298958, phi_roll: -0.025467212911971505, phi_yaw: -0.08770865294682383, phi_add: 0.11130169177473731, dphi_roll: 0.25620820444667836, dphi_yaw: 0.05745239022093057, dphi_add: 0.054205012994691326, bias: 0.17491498854948445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332715398686594, inter_leg: 1.132973575535254, stance_knee: 1.0051348487464777, swing_knee: 1.0182786338307706, stance_ankle: 1.0211767627864146, swing_ankle: 1.000509424479988, hip_adduction: 1.0047031591791837}
    pd_gains:
      upper_body: {kp: 36.85742504089169, kd: 1.1131682918093966}
      inter_leg: {kp: 28.08777783400014, kd: 0.2331344947563604}
      stance_knee: {kp: 39.60485192976073, kd: 1.293672985975815}
      swing_knee: {kp: 2.6804633288142505, kd: 0.10160442355997515}
      stance_ankle: {kp: 34.37464755385905, kd: 0.46439381093027504}
      swing_ankle: {kp: 6.704139995788915, kd: 0.4438295106835749}
      hip_adduction: {kp: 15.622616857191264, kd: 1.0742015104450424}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1253936549146022, phi_a_st: 0.06596361264159105, dphi_b: -0.11283195003491209, dphi_k_st: 0.07309450041085071, dphi_k_sw: 0.0914833966030946, dphi_a_st: -0.06123629299071679, bias: -0.24643922410149274}
      inter_leg: {phi_t_st: 0.13912656440260676, phi_il: 0.058346369103012885, phi_k_st: 0.044261692202351585, phi_k_sw: -0.0755730830666718, phi_a_st: 0.026553617938224375, dphi_il: -0.279066317189586, bias: 0.7232134504527521}
      stance_knee: {phi_k_st: -0.13179487018553715, dphi_k_st: 0.07314892842934341, bias: 0.13020971237173593}
      swing_knee: {phi_k_sw: 0.10289338847595204, dphi_k_sw: -0.015390230286870806, bias: -0.12775550369997898}
      stance_ankle: {phi_b: -0.04891582595421232, phi_k_st: -0.029090279529086858, phi_a_st: 0.1792502220995255, phi_a_sw: 0.121966390161671, dphi_t_st: 0.013792076845662457, dphi_il: 0.06040596750663798, dphi_k_st: -0.195770485879126, dphi_a_st: -0.008213489954973119, dphi_a_sw: 0.04631368534796575, bias: -0.42386626946086803}
      swing_ankle: {phi_a_sw: -0.0546580228478503, dphi_a_sw: 0.03615675064463011, bias: -0.024002445450756377}
      hip_adduction: {phi_a_st: 0.07238583239026491, dphi_a_st: 0.04726337985507625, phi_roll: -0.024884810510958113, phi_yaw: -0.09185970812411333, phi_add: 0.07573078018491149, dphi_roll: 0.28553444352813756, dphi_yaw: 0.07104240512320026, dphi_add: 0.04929318328694155, bias: 0.1517937873013072}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.907940101954168, inter_leg: 1.1369940487023253, stance_knee: 1.0001120102731431, swing_knee: 1.0718641498324, stance_ankle: 1.0226418578206398, swing_ankle: 0.9924721150504707, hip_adduction: 1.0275917986544478}
    pd_gains:
      upper_body: {kp: 36.83897567254821, kd: 1.0917590342152892}
      inter_leg: {kp: 28.099225232281395, kd: 0.3022175309087332}
      stance_knee: {kp: 39.60664460837098, kd: 1.2559938187162862}
      swing_knee: {kp: 2.7126703766095797, kd: 0.09003202678918894}
      stance_ankle: {kp: 34.42139523647565, kd: 0.4426710729561802}
      swing_ankle: {kp: 6.695873994928292, kd: 0.4249386755602326}
      hip_adduction: {kp: 15.585127851678543, kd: 1.067313333735274}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15628693577386718, phi_a_st: 0.09940159176830277, dphi_b: -0.16263502730514245, dphi_k_st: 0.077518768211879, dphi_k_sw: 0.0786518747972126, dphi_a_st: -0.06856969403715235, bias: -0.22023766385333318}
      inter_leg: {phi_t_st: 0.13488709772246468, phi_il: 0.055915567131849316, phi_k_st: -0.0017789594966649037, phi_k_sw: -0.05197788484666438, phi_a_st: 0.028306625932167897, dphi_il: -0.26093581962385415, bias: 0.7259063857725819}
      stance_knee: {phi_k_st: -0.13472728831275263, dphi_k_st: 0.06725963331915025, bias: 0.11472469303196821}
      swing_knee: {phi_k_sw: 0.0912568411400657, dphi_k_sw: -0.08031884573608217, bias: -0.11017532137926277}
      stance_ankle: {phi_b: -0.03128416489129879, phi_k_st: -0.04611312959461542, phi_a_st: 0.16723036883655842, phi_a_sw: 0.14705917946480845, dphi_t_st: 0.035395587002740786, dphi_il: 0.0768830127886342, dphi_k_st: -0.15861688655677483, dphi_a_st: -0.005100701375817057, dphi_a_sw: 0.03492664118732538, bias: -0.4110449068574815}
      swing_ankle: {phi_a_sw: -0.04168867399016079, dphi_a_sw: 0.025071967540924747, bias: 0.00818558094182079}
      hip_adduction: {phi_a_st: 0.07537216704773263, dphi_a_st: 0.040698581042637, phi_roll: -0.03126168927074953, phi_yaw: -0.07628752558902728, phi_add: 0.09765232736499035, dphi_roll: 0.26380658595637846, dphi_yaw: 0.047080039778798724, dphi_add: 0.05873492972541816, bias: 0.16759759609859728}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9200316117821283, inter_leg: 1.1256391729849498, stance_knee: 1.0027075489600084, swing_knee: 1.041132777972067, stance_ankle: 1.0007767480527607, swing_ankle: 0.988646900522948, hip_adduction: 1.0056243484850578}
    pd_gains:
      upper_body: {kp: 36.848713749787564, kd: 1.0887928146812824}
      inter_leg: {kp: 28.079777677575038, kd: 0.2645054766439862}
      stance_knee: {kp: 39.59805062002624, kd: 1.2590107421973713}
      swing_knee: {kp: 2.6783423101048776, kd: 0.07343907018233145}
      stance_ankle: {kp: 34.41851706382894, kd: 0.45027795559780187}
      swing_ankle: {kp: 6.681268870261592, kd: 0.42911581598673976}
      hip_adduction: {kp: 15.552963861022109, kd: 1.1176102443532416}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1173155340708694, phi_a_st: 0.07835929222476189, dphi_b: -0.1204131478982393, dphi_k_st: 0.06515701529401995, dphi_k_sw: 0.09589686837535773, dphi_a_st: -0.0900970353121226, bias: -0.23417124302547668}
      inter_leg: {phi_t_st: 0.14692281164217622, phi_il: 0.06036822915972114, phi_k_st: 0.02864208855981104, phi_k_sw: -0.07993138574591828, phi_a_st: 0.017037919675944094, dphi_il: -0.25327283803690964, bias: 0.729246097208568}
      stance_knee: {phi_k_st: -0.1089211597608597, dphi_k_st: 0.023477881253552577, bias: 0.13026468800593133}
      swing_knee: {phi_k_sw: 0.10717443595322274, dphi_k_sw: -0.052292357957435545, bias: -0.08697418392875816}
      stance_ankle: {phi_b: -0.03263037727145699, phi_k_st: -0.05051924857322401, phi_a_st: 0.1564206767280215, phi_a_sw: 0.12316073199176149, dphi_t_st: 0.0639629148165244, dphi_il: 0.06755342515616762, dphi_k_st: -0.15183159872641355, dphi_a_st: -0.023945668088946766, dphi_a_sw: 0.04350023218986211, bias: -0.40526323530588065}
      swing_ankle: {phi_a_sw: -0.0937486048810027, dphi_a_sw: 0.05518073863097774, bias: -0.03200029470144776}
      hip_adduction: {phi_a_st: 0.0694888061682648, dphi_a_st: 0.08962863804807504, phi_roll: -0.02300047700507303, phi_yaw: -0.1005594065298469, phi_add: 0.0585175507522366, dphi_roll: 0.25619849636165787, dphi_yaw: 0.07512243544000358, dphi_add: 0.05186579527506592, bias: 0.17840839008437415}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9303118115993461, inter_leg: 1.127190173997741, stance_knee: 0.990644650936258, swing_knee: 1.0252502296266217, stance_ankle: 0.9887420131505031, swing_ankle: 0.9950833438510173, hip_adduction: 0.9858505157129245}
    pd_gains:
      upper_body: {kp: 36.85351688979913, kd: 1.0668059112736006}
      inter_leg: {kp: 28.091502164877063, kd: 0.24102545438096615}
      stance_knee: {kp: 39.625554863239124, kd: 1.2969586453893713}
      swing_knee: {kp: 2.6752299147541114, kd: 0.09265250105179676}
      stance_ankle: {kp: 34.39654739638006, kd: 0.45249130254598346}
      swing_ankle: {kp: 6.679155536888488, kd: 0.4442641866607245}
      hip_adduction: {kp: 15.625199525272622, kd: 1.104391823491364}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15055060765362985, phi_a_st: 0.07531745136086182, dphi_b: -0.11055485415537249, dphi_k_st: 0.06890585494389664, dphi_k_sw: 0.09455941492760808, dphi_a_st: -0.07929734478014687, bias: -0.20808934413077626}
      inter_leg: {phi_t_st: 0.15201438666229927, phi_il: 0.06625535326833044, phi_k_st: 0.042868776232622266, phi_k_sw: -0.047070053304730596, phi_a_st: -0.0031732916631013073, dphi_il: -0.24732554924665145, bias: 0.7188682880816122}
      stance_knee: {phi_k_st: -0.12383226045399771, dphi_k_st: 0.032489483905461615, bias: 0.11542249570098319}
      swing_knee: {phi_k_sw: 0.09408880802754965, dphi_k_sw: -0.08256111305060716, bias: -0.10617129775538743}
      stance_ankle: {phi_b: -0.021149326141650757, phi_k_st: -0.08174875539133168, phi_a_st: 0.1817680711604661, phi_a_sw: 0.1504258567889448, dphi_t_st: 0.015134004139054039, dphi_il: 0.056290243598962064, dphi_k_st: -0.14898511733993267, dphi_a_st: -0.009063895118074938, dphi_a_sw: 0.05309568859754302, bias: -0.3934961567270298}
      swing_ankle: {phi_a_sw: -0.04364515588532424, dphi_a_sw: 0.03047863894656662, bias: -0.035811314989444405}
      hip_adduction: {phi_a_st: 0.06486344450555531, dphi_a_st: 0.12408864459896503, phi_roll: -0.0032505054489114856, phi_yaw: -0.08161316546202525, phi_add: 0.11380164905915376, dphi_roll: 0.2832858577127262, dphi_yaw: 0.0702300534266562, dphi_add: 0.0669718060247499, bias: 0.15310286909257917}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9095821991151105, inter_leg: 1.125858264146982, stance_knee: 1.0228511035058439, swing_knee: 1.0543063346270294, stance_ankle: 1.018162114730422, swing_ankle: 1.0025298040264865, hip_adduction: 1.037216275307802}
    pd_gains:
      upper_body: {kp: 36.84981427389484, kd: 1.1073960348468657}
      inter_leg: {kp: 28.06911920419437, kd: 0.2625862476042415}
      stance_knee: {kp: 39.61500730701378, kd: 1.265724292746474}
      swing_knee: {kp: 2.683236002065696, kd: 0.08706394099653572}
      stance_ankle: {kp: 34.44854170251208, kd: 0.44810548478113027}
      swing_ankle: {kp: 6.695462112433205, kd: 0.42777645073478354}
      hip_adduction: {kp: 15.581193948550805, kd: 1.1146992355129794}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14635976976174347, phi_a_st: 0.07692792894586596, dphi_b: -0.11862745692028412, dphi_k_st: 0.04085345047497805, dphi_k_sw: 0.10401413265311281, dphi_a_st: -0.061101101088518336, bias: -0.20701689021713496}
      inter_leg: {phi_t_st: 0.11610699951329068, phi_il: 0.06340787259953809, phi_k_st: 0.004615180679515644, phi_k_sw: -0.056028074860451825, phi_a_st: 0.016868287499895492, dphi_il: -0.23164898160151456, bias: 0.7326252479318452}
      stance_knee: {phi_k_st: -0.1359367822189278, dphi_k_st: 0.06943330958573914, bias: 0.11870471133759733}
      swing_knee: {phi_k_sw: 0.07659341732744605, dphi_k_sw: -0.07949901209062438, bias: -0.14348259802628444}
      stance_ankle: {phi_b: -0.017464834811583778, phi_k_st: -0.05475969016353629, phi_a_st: 0.18283273294057314, phi_a_sw: 0.15481981142099693, dphi_t_st: 0.02747786849078792, dphi_il: 0.0996228920068738, dphi_k_st: -0.1548373649992665, dphi_a_st: -0.0037766688846468987, dphi_a_sw: 0.06436188781449545, bias: -0.4188617655806713}
      swing_ankle: {phi_a_sw: -0.05211649255432819, dphi_a_sw: 0.030277387917574127, bias: -0.03132112263279331}
      hip_adduction: {phi_a_st: 0.07003237946004219, dphi_a_st: 0.05698674888011546, phi_roll: -0.03877572476688529, phi_yaw: -0.10245590874462118, phi_add: 0.0301224799922036, dphi_roll: 0.2916893483074979, dphi_yaw: 0.07382750170545815, dphi_add: 0.05795369635106999, bias: 0.17188451271011032}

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
      upper_body: {kp: 36.85719512119894, kd: 1.0961139663995365}
      inter_leg: {kp: 28.084300523902584, kd: 0.26104553604243314}
      stance_knee: {kp: 39.60621345160772, kd: 1.265526456122158}
      swing_knee: {kp: 2.669432602217984, kd: 0.08670379903665744}
      stance_ankle: {kp: 34.392702842933, kd: 0.44647498519261697}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.45322953620300055}
      hip_adduction: {kp: 15.606379102975215, kd: 1.0548408896292172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1533397026227375, phi_a_st: 0.06963435733915857, dphi_b: -0.1157478375464887, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.08066132056225901, dphi_a_st: -0.06807478547305863, bias: -0.20187667019636932}
      inter_leg: {phi_t_st: 0.14137299062537179, phi_il: 0.06754286925636718, phi_k_st: 0.010963860555329084, phi_k_sw: -0.050527925888372086, phi_a_st: 0.013287746544471127, dphi_il: -0.24472192810404794, bias: 0.7214725351174748}
      stance_knee: {phi_k_st: -0.1379363170983893, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.013980777056492937, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.029362464378239042, phi_k_st: -0.0801253944523631, phi_a_st: 0.16658976354741514, phi_a_sw: 0.14326541733871873, dphi_t_st: 0.03556471977598308, dphi_il: 0.07077483886176182, dphi_k_st: -0.1932487174058659, dphi_a_st: -0.006723287920641128, dphi_a_sw: 0.0708832335051029, bias: -0.3976356063685106}
      swing_ankle: {phi_a_sw: -0.04492005467434904, dphi_a_sw: 0.027427808378096746, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.07243922564704497, dphi_a_st: 0.04083071823899307, phi_roll: -0.03502042875596479, phi_yaw: -0.08431320521136652, phi_add: 0.09697092897552365, dphi_roll: 0.29859106363624055, dphi_yaw: 0.06109502621124425, dphi_add: 0.059632571537896466, bias: 0.15353447805366874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.957543354943885, inter_leg: 1.1177195978527559, stance_knee: 1.0035500274842857, swing_knee: 1.0786177881961998, stance_ankle: 0.9833339316957636, swing_ankle: 0.9591445992761329, hip_adduction: 1.0116571394576745}
    pd_gains:
      upper_body: {kp: 36.85596587828807, kd: 1.0697108090866325}
      inter_leg: {kp: 28.090947703314946, kd: 0.3171344148949301}
      stance_knee: {kp: 39.66475285763078, kd: 1.2744367076758651}
      swing_knee: {kp: 2.7015600927552876, kd: 0.07427690892551635}
      stance_ankle: {kp: 34.43721905270193, kd: 0.4397381346810648}
      swing_ankle: {kp: 6.7021681816427545, kd: 0.42253824144622903}
      hip_adduction: {kp: 15.55646261616211, kd: 1.0677971544744644}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1497574130822423, phi_a_st: 0.08743997335906034, dphi_b: -0.14832608283279608, dphi_k_st: 0.06902934203734302, dphi_k_sw: 0.07937598023329231, dphi_a_st: -0.06847474475324279, bias: -0.2357234159177199}
      inter_leg: {phi_t_st: 0.1544681036329036, phi_il: 0.08812566880100116, phi_k_st: 0.004585966633211605, phi_k_sw: -0.06683014402868853, phi_a_st: 0.03399282806022801, dphi_il: -0.2707281489740288, bias: 0.7352284946632258}
      stance_knee: {phi_k_st: -0.11796657924051598, dphi_k_st: 0.023171614324104597, bias: 0.10490238064552312}
      swing_knee: {phi_k_sw: 0.09632700561808168, dphi_k_sw: -0.05417919589262043, bias: -0.11308886114456716}
      stance_ankle: {phi_b: -0.026381485177581748, phi_k_st: -0.050563095895339756, phi_a_st: 0.17587442268080952, phi_a_sw: 0.13936380153798475, dphi_t_st: 0.03217275826529595, dphi_il: 0.07038022892832252, dphi_k_st: -0.15628005717902646, dphi_a_st: -0.018117390912225466, dphi_a_sw: 0.031058200155397633, bias: -0.42111365864590067}
      swing_ankle: {phi_a_sw: -0.036992408429947526, dphi_a_sw: 0.03359639906715381, bias: -0.01273904096710496}
      hip_adduction: {phi_a_st: 0.06227865490425205, dphi_a_st: 0.03742394386276725, phi_roll: -0.02403254515970651, phi_yaw: -0.0890402409850458, phi_add: 0.10672487867581194, dphi_roll: 0.2480960183736686, dphi_yaw: 0.06314853050016007, dphi_add: 0.04835231211074407, bias: 0.19826849792232212}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9345767615703775, inter_leg: 1.1394060805656991, stance_knee: 0.9914733112468431, swing_knee: 1.053253016418705, stance_ankle: 0.9992373655247844, swing_ankle: 0.9935113233750489, hip_adduction: 1.0378278764543163}
    pd_gains:
      upper_body: {kp: 36.861315519660884, kd: 1.0907295437120348}
      inter_leg: {kp: 28.085927501366122, kd: 0.2533209926279957}
      stance_knee: {kp: 39.61801600583564, kd: 1.2647909334785228}
      swing_knee: {kp: 2.6808548440456432, kd: 0.07838849364802508}
      stance_ankle: {kp: 34.46640453323785, kd: 0.44132407229295184}
      swing_ankle: {kp: 6.678493453205969, kd: 0.44141459449546466}
      hip_adduction: {kp: 15.57930984212509, kd: 1.1136382194859304}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1355096945005301, phi_a_st: 0.08755039775826291, dphi_b: -0.1197743881838169, dphi_k_st: 0.07131803514738583, dphi_k_sw: 0.09672692945439132, dphi_a_st: -0.0726932291458681, bias: -0.2022291118471968}
      inter_leg: {phi_t_st: 0.14571463534936097, phi_il: 0.07637216014380746, phi_k_st: 0.019825699804376564, phi_k_sw: -0.055200525139099205, phi_a_st: -0.006618297444921973, dphi_il: -0.2833176391528723, bias: 0.7136337598811042}
      stance_knee: {phi_k_st: -0.11588512902783006, dphi_k_st: 0.019788495117491343, bias: 0.11519266367534443}
      swing_knee: {phi_k_sw: 0.06330281306761414, dphi_k_sw: -0.07131612924699979, bias: -0.12405150016314462}
      stance_ankle: {phi_b: -0.029762938536628793, phi_k_st: -0.03309179804125419, phi_a_st: 0.15759004562008982, phi_a_sw: 0.12125413804955978, dphi_t_st: 0.03757545440284952, dphi_il: 0.07246969095094079, dphi_k_st: -0.18324708173238383, dphi_a_st: -0.007409135324008768, dphi_a_sw: 0.042969412594291045, bias: -0.4074208360785755}
      swing_ankle: {phi_a_sw: -0.0398350665915708, dphi_a_sw: 0.01781521823097445, bias: -0.0251981539591431}
      hip_adduction: {phi_a_st: 0.06918877667157834, dphi_a_st: 0.08461236289347757, phi_roll: -0.011868980339265414, phi_yaw: -0.09426333379441025, phi_add: 0.0964733234575471, dphi_roll: 0.29892491290469714, dphi_yaw: 0.059702662785786065, dphi_add: 0.03522492700190392, bias: 0.17769059197755593}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9431763209241901, inter_leg: 1.1454568094200626, stance_knee: 1.0177016600530044, swing_knee: 1.0507088978567818, stance_ankle: 1.0271353100620608, swing_ankle: 0.9696088402171053, hip_adduction: 1.0090663818141596}
    pd_gains:
      upper_body: {kp: 36.83984406930277, kd: 1.071932596402825}
      inter_leg: {kp: 28.08825352560107, kd: 0.2579703316214468}
      stance_knee: {kp: 39.615249925665324, kd: 1.2666528376764346}
      swing_knee: {kp: 2.699837257267269, kd: 0.09556520295388825}
      stance_ankle: {kp: 34.42615265116732, kd: 0.45584886766146654}
      swing_ankle: {kp: 6.683178901697552, kd: 0.4197321325230851}
      hip_adduction: {kp: 15.560065671979222, kd: 1.1030021445423517}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13687184660412666, phi_a_st: 0.04839439902988703, dphi_b: -0.15768235644041373, dphi_k_st: 0.05008468316276744, dphi_k_sw: 0.10256430632238223, dphi_a_st: -0.07329291267507436, bias: -0.23789613732811934}
      inter_leg: {phi_t_st: 0.13186222200706116, phi_il: 0.06869033400129078, phi_k_st: 0.042712559755400885, phi_k_sw: -0.06885228357154943, phi_a_st: 0.025887073378897563, dphi_il: -0.2448205824327891, bias: 0.733561518944287}
      stance_knee: {phi_k_st: -0.14025238474215868, dphi_k_st: -0.0028483996229535886, bias: 0.12162632017689974}
      swing_knee: {phi_k_sw: 0.09327025916260835, dphi_k_sw: -0.053334949219902346, bias: -0.07652605204936191}
      stance_ankle: {phi_b: -0.031240360654764893, phi_k_st: -0.05790743924507248, phi_a_st: 0.16875771407585702, phi_a_sw: 0.12534915614057754, dphi_t_st: 0.03624902531328811, dphi_il: 0.06893826677794475, dphi_k_st: -0.15000802052926046, dphi_a_st: -0.009529832672871184, dphi_a_sw: 0.03855627274319647, bias: -0.4114467844825739}
      swing_ankle: {phi_a_sw: -0.05017001722325017, dphi_a_sw: 0.042350910769486966, bias: -0.027200173306381904}
      hip_adduction: {phi_a_st: 0.07139402188111908, dphi_a_st: 0.07076962278396964, phi_roll: -0.03472255470896488, phi_yaw: -0.07953243900871251, phi_add: 0.07275572432386089, dphi_roll: 0.28822036287926134, dphi_yaw: 0.059170647907773904, dphi_add: 0.05692494440484734, bias: 0.17224359554627283}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9456383167344911, inter_leg: 1.134527491223632, stance_knee: 1.0082783927915935, swing_knee: 1.0296378783674431, stance_ankle: 1.02813541488492, swing_ankle: 0.9802706214992181, hip_adduction: 0.9875351642524067}
    pd_gains:
      upper_body: {kp: 36.87210042884307, kd: 1.091295017749803}
      inter_leg: {kp: 28.07838889286969, kd: 0.2660578643338248}
      stance_knee: {kp: 39.59558394988501, kd: 1.2801247881353726}
      swing_knee: {kp: 2.6687477488837548, kd: 0.07937193095633721}
      stance_ankle: {kp: 34.38034320756955, kd: 0.4518277334785}
      swing_ankle: {kp: 6.691566351412502, kd: 0.4531813944757858}
      hip_adduction: {kp: 15.610604334745812, kd: 1.0874476670210909}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13300520568816285, phi_a_st: 0.06816298820897188, dphi_b: -0.11902304170991573, dphi_k_st: 0.0655758665770649, dphi_k_sw: 0.1228200234532035, dphi_a_st: -0.09304564650598804, bias: -0.1995296721629136}
      inter_leg: {phi_t_st: 0.13818493151898087, phi_il: 0.08070474748892197, phi_k_st: 0.010021787250919744, phi_k_sw: -0.05667302655863428, phi_a_st: 0.025458210465175123, dphi_il: -0.24367662636154389, bias: 0.7231401082156784}
      stance_knee: {phi_k_st: -0.12932159627626283, dphi_k_st: 0.03364218650564405, bias: 0.1373643209229855}
      swing_knee: {phi_k_sw: 0.0898432815700965, dphi_k_sw: -0.020787674080437003, bias: -0.1240464813995369}
      stance_ankle: {phi_b: -0.027967990625227774, phi_k_st: -0.07653626028220367, phi_a_st: 0.16678446669935293, phi_a_sw: 0.14190569055607496, dphi_t_st: 0.023359286921812626, dphi_il: 0.08516893892121505, dphi_k_st: -0.20399284451140157, dphi_a_st: -0.0034045602296420463, dphi_a_sw: 0.062328513598520506, bias: -0.40129911116327505}
      swing_ankle: {phi_a_sw: -0.051638192599322404, dphi_a_sw: 0.02324576774969859, bias: -0.02866661831705728}
      hip_adduction: {phi_a_st: 0.07595368053989372, dphi_a_st: 0.0649404464365383, phi_roll: -0.03639452065762478, phi_yaw: -0.09088442019549677, phi_add: 0.06520263716236104, dphi_roll: 0.2961724840860332, dphi_yaw: 0.06450601380292749, dphi_add: 0.0557209063102656, bias: 0.15315080094894162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382647552419322, inter_leg: 1.1557853637547637, stance_knee: 1.0087249557878029, swing_knee: 1.0730113986948728, stance_ankle: 0.9622905438886875, swing_ankle: 0.9760521325733268, hip_adduction: 1.000502812619973}
    pd_gains:
      upper_body: {kp: 36.84536120344891, kd: 1.1000272453112767}
      inter_leg: {kp: 28.09050428560425, kd: 0.2561317528304221}
      stance_knee: {kp: 39.63709998654765, kd: 1.2681235578953767}
      swing_knee: {kp: 2.688408149596208, kd: 0.08530618631214618}
      stance_ankle: {kp: 34.437931903888646, kd: 0.4331075334973327}
      swing_ankle: {kp: 6.703099374349922, kd: 0.4148359020343668}
      hip_adduction: {kp: 15.571968014497346, kd: 1.0617703181091467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15402112371755658, phi_a_st: 0.06684938184273949, dphi_b: -0.11530064923567719, dphi_k_st: 0.07416420550629765, dphi_k_sw: 0.08398284499004921, dphi_a_st: -0.09357744114515484, bias: -0.24190713511882053}
      inter_leg: {phi_t_st: 0.1580421087750499, phi_il: 0.05954984302161427, phi_k_st: 0.03509704380768362, phi_k_sw: -0.04713573674742788, phi_a_st: 0.018826920032483638, dphi_il: -0.26554195574241996, bias: 0.711703372706082}
      stance_knee: {phi_k_st: -0.11537172656230292, dphi_k_st: 0.032099336810203535, bias: 0.12819461635922502}
      swing_knee: {phi_k_sw: 0.09359334917774954, dphi_k_sw: -0.018523233253474304, bias: -0.1268675890428565}
      stance_ankle: {phi_b: -0.02263379633478637, phi_k_st: -0.06267790564657043, phi_a_st: 0.17685164901650594, phi_a_sw: 0.1457444138469991, dphi_t_st: 0.02461867952566874, dphi_il: 0.09099542709460968, dphi_k_st: -0.1523378769854923, dphi_a_st: -0.019662601580169865, dphi_a_sw: 0.03203188639092096, bias: -0.4042321030072859}
      swing_ankle: {phi_a_sw: -0.03790704694488393, dphi_a_sw: 0.05545540692871964, bias: -0.00785164044780429}
      hip_adduction: {phi_a_st: 0.062078232183542914, dphi_a_st: 0.05601381718006107, phi_roll: -0.007847556349070315, phi_yaw: -0.06749167448309043, phi_add: 0.06759922472467907, dphi_roll: 0.2647509323608996, dphi_yaw: 0.053335507020140734, dphi_add: 0.04451548362813578, bias: 0.16608568143194347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380674029073031, inter_leg: 1.1347778677695126, stance_knee: 1.0108212023345429, swing_knee: 1.053681041617771, stance_ankle: 1.0066432266667171, swing_ankle: 0.9703400676975337, hip_adduction: 1.0049517842467586}
    pd_gains:
      upper_body: {kp: 36.843202766821776, kd: 1.0995579255784385}
      inter_leg: {kp: 28.02259962820595, kd: 0.2629923927697926}
      stance_knee: {kp: 39.62071308242502, kd: 1.2763211718583503}
      swing_knee: {kp: 2.6733644430324577, kd: 0.07163164211826294}
      stance_ankle: {kp: 34.38971154839042, kd: 0.4448611587597458}
      swing_ankle: {kp: 6.673878573779348, kd: 0.4204910835374272}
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
      upper_body: {phi_b: 0.13329857568949133, phi_a_st: 0.08227563928728504, dphi_b: -0.14961722192661928, dphi_k_st: 0.05430092700040258, dphi_k_sw: 0.08682379665032032, dphi_a_st: -0.08785669191749478, bias: -0.2455787954128135}
      inter_leg: {phi_t_st: 0.1492143603274471, phi_il: 0.059579972362480485, phi_k_st: 0.024753485852815393, phi_k_sw: -0.06321913709979513, phi_a_st: 0.02059804959462076, dphi_il: -0.2842937814672638, bias: 0.7297534285837066}
      stance_knee: {phi_k_st: -0.13125100066808335, dphi_k_st: 0.07706289417398077, bias: 0.11589300459766329}
      swing_knee: {phi_k_sw: 0.08701665753090183, dphi_k_sw: -0.018646096993449744, bias: -0.13218565233669843}
      stance_ankle: {phi_b: -0.039840534973868524, phi_k_st: -0.03575956781494853, phi_a_st: 0.17335478587232947, phi_a_sw: 0.13108135119748218, dphi_t_st: 0.039823492279076486, dphi_il: 0.05829594041100388, dphi_k_st: -0.15340559456148653, dphi_a_st: -0.002927140686029315, dphi_a_sw: 0.03917071178646759, bias: -0.41013113539592433}
      swing_ankle: {phi_a_sw: -0.05122353850194882, dphi_a_sw: 0.0401340076079372, bias: -0.03268372395291053}
      hip_adduction: {phi_a_st: 0.062411985349412225, dphi_a_st: 0.03303915384704659, phi_roll: -0.02880616993789459, phi_yaw: -0.07527609933316093, phi_add: 0.06270952614098146, dphi_roll: 0.2737119278733224, dphi_yaw: 0.06771841587401171, dphi_add: 0.04611376616579725, bias: 0.17848846590647904}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9746086126734484, inter_leg: 1.1211373794148762, stance_knee: 0.9739950211932389, swing_knee: 1.0441375014431857, stance_ankle: 0.9541621471538148, swing_ankle: 0.9895781005410509, hip_adduction: 1.0323905507530928}
    pd_gains:
      upper_body: {kp: 36.85944336721465, kd: 1.0961655334238947}
      inter_leg: {kp: 28.074269658149746, kd: 0.28304515710325545}
      stance_knee: {kp: 39.60619798039609, kd: 1.2580629577736915}
      swing_knee: {kp: 2.700544462191252, kd: 0.07210358524760604}
      stance_ankle: {kp: 34.432046641802145, kd: 0.4741009841010731}
      swing_ankle: {kp: 6.688150822347112, kd: 0.42439414266724984}
      hip_adduction: {kp: 15.58311024379237, kd: 1.1041634035799641}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14516290343324117, phi_a_st: 0.09788415602906646, dphi_b: -0.14876122021641414, dphi_k_st: 0.08422658301047514, dphi_k_sw: 0.1088932586573603, dphi_a_st: -0.0509269642135468, bias: -0.2154448697998009}
      inter_leg: {phi_t_st: 0.15544418925786774, phi_il: 0.09254891414723966, phi_k_st: 0.012731039401771543, phi_k_sw: -0.049605810549280205, phi_a_st: 0.02347022102891773, dphi_il: -0.2456049107219709, bias: 0.6993655142813351}
      stance_knee: {phi_k_st: -0.1394708007545694, dphi_k_st: -0.002160126621081496, bias: 0.12687845106218024}
      swing_knee: {phi_k_sw: 0.09359224747325189, dphi_k_sw: -0.019004505765320374, bias: -0.08329384962964169}
      stance_ankle: {phi_b: -0.004282360575907845, phi_k_st: -0.04677297143891121, phi_a_st: 0.15083111039795477, phi_a_sw: 0.13902545104985106, dphi_t_st: 0.055845433556724555, dphi_il: 0.06211599343708102, dphi_k_st: -0.18331424375854016, dphi_a_st: 0.020224851276415004, dphi_a_sw: 0.056290740814450055, bias: -0.39519370098967627}
      swing_ankle: {phi_a_sw: -0.0639000523310655, dphi_a_sw: 0.0267634645534523, bias: -0.007270040004227341}
      hip_adduction: {phi_a_st: 0.06682566952938007, dphi_a_st: 0.04517326543914904, phi_roll: -0.04182741404275516, phi_yaw: -0.08402308925777982, phi_add: 0.09145715589053936, dphi_roll: 0.28989469618711494, dphi_yaw: 0.04786694213480782, dphi_add: 0.029495536267618118, bias: 0.17078421148820516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9677000299206581, inter_leg: 1.169844999534749, stance_knee: 0.9963818946803548, swing_knee: 1.0736428700606282, stance_ankle: 0.9770730010754617, swing_ankle: 0.9715287678028903, hip_adduction: 0.9952818418147397}
    pd_gains:
      upper_body: {kp: 36.84056464336382, kd: 1.1036810328622007}
      inter_leg: {kp: 28.085548334124795, kd: 0.2947979831056911}
      stance_knee: {kp: 39.65525282223566, kd: 1.2741807016989912}
      swing_knee: {kp: 2.7184262923080715, kd: 0.09374662234713388}
      stance_ankle: {kp: 34.43037000763121, kd: 0.43970855254180197}
      swing_ankle: {kp: 6.704821627245727, kd: 0.41536626645980723}
      hip_adduction: {kp: 15.569303772835497, kd: 1.057932712870645}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15919074128017444, phi_a_st: 0.09647819369966784, dphi_b: -0.15461837965673025, dphi_k_st: 0.07576763724763641, dphi_k_sw: 0.08885488413997408, dphi_a_st: -0.07517587926310028, bias: -0.24158451357780458}
      inter_leg: {phi_t_st: 0.12623138682846005, phi_il: 0.09517548933312231, phi_k_st: 0.02605001741363476, phi_k_sw: -0.06292112135212383, phi_a_st: 0.038097424120137086, dphi_il: -0.25553781539996934, bias: 0.7456752511801501}
      stance_knee: {phi_k_st: -0.11502736556450421, dphi_k_st: 0.02825124499317315, bias: 0.08110494831685658}
      swing_knee: {phi_k_sw: 0.0988479760109327, dphi_k_sw: -0.04891188612629559, bias: -0.10656029476302234}
      stance_ankle: {phi_b: -0.016072733166924605, phi_k_st: -0.06921527411725217, phi_a_st: 0.17874841938174305, phi_a_sw: 0.1428605664973804, dphi_t_st: 0.03342796891816729, dphi_il: 0.06746605473888471, dphi_k_st: -0.16477564460981625, dphi_a_st: -0.024051056013975, dphi_a_sw: 0.02592031362347186, bias: -0.3960414446567396}
      swing_ankle: {phi_a_sw: -0.03640641825445392, dphi_a_sw: 0.015958005507569147, bias: -0.004734954897795778}
      hip_adduction: {phi_a_st: 0.06634791806682884, dphi_a_st: 0.0333016024008319, phi_roll: -0.028596079960824784, phi_yaw: -0.076550738398264, phi_add: 0.1016855852855512, dphi_roll: 0.2600687629182177, dphi_yaw: 0.05700020009388712, dphi_add: 0.052973533244241186, bias: 0.17404092440780997}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.157546745565172, stance_knee: 0.999711869830698, swing_knee: 1.0559814064922313, stance_ankle: 0.9834042288981178, swing_ankle: 0.9776879651030728, hip_adduction: 0.9949804182004681}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.093774005538041}
      inter_leg: {kp: 28.014615698374822, kd: 0.2519623312487574}
      stance_knee: {kp: 39.63967143401343, kd: 1.2747213076533297}
      swing_knee: {kp: 2.671306230590047, kd: 0.0689712535232344}
      stance_ankle: {kp: 34.43081370954005, kd: 0.4251102118998325}
      swing_ankle: {kp: 6.655386268313722, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.567642374262597, kd: 1.0937733150127016}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13825617658572967, phi_a_st: 0.0877682717968584, dphi_b: -0.11585754170661933, dphi_k_st: 0.07956561265432117, dphi_k_sw: 0.10535499093849804, dphi_a_st: -0.07542636491231143, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.1509180393643103, phi_il: 0.053043672713408645, phi_k_st: 0.03377995803108643, phi_k_sw: -0.04061684487526865, phi_a_st: 0.02447047467562471, dphi_il: -0.25784921774019304, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.13558402810265147, dphi_k_st: 0.026496834556219172, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.09670147340295865, dphi_k_sw: -0.016961213111797758, bias: -0.08677476470191635}
      stance_ankle: {phi_b: -0.014804653915902122, phi_k_st: -0.06270478680685487, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.024536503007935032, dphi_il: 0.0643709635883626, dphi_k_st: -0.16471710267590076, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.04391936175343184, bias: -0.3984353084363736}
      swing_ankle: {phi_a_sw: -0.04364321862512688, dphi_a_sw: 0.04621240866294045, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.039665855145531934, phi_roll: -0.015875991441306612, phi_yaw: -0.06821076977408778, phi_add: 0.09432794009120289, dphi_roll: 0.26284634730568407, dphi_yaw: 0.051463857398215185, dphi_add: 0.06601445585869561, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163136732708349, inter_leg: 1.1336021412282151, stance_knee: 1.0318022824791844, swing_knee: 1.0477998894491611, stance_ankle: 1.019045619043132, swing_ankle: 0.9933678881985585, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.860340380103416, kd: 1.0999289496503555}
      inter_leg: {kp: 28.089013219195554, kd: 0.26458609777278413}
      stance_knee: {kp: 39.60726946005684, kd: 1.260383246156625}
      swing_knee: {kp: 2.675964511849287, kd: 0.08663285284892745}
      stance_ankle: {kp: 34.4454902651479, kd: 0.45574631842663715}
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
      upper_body: {phi_b: 0.14212957765777884, phi_a_st: 0.0719426782652183, dphi_b: -0.1247190340080371, dphi_k_st: 0.039304079147168075, dphi_k_sw: 0.0972665821023404, dphi_a_st: -0.06429604886662676, bias: -0.20733323450891947}
      inter_leg: {phi_t_st: 0.13277097567439766, phi_il: 0.057002646695339915, phi_k_st: 0.00573641398646044, phi_k_sw: -0.0514074058152653, phi_a_st: 0.009311755003510105, dphi_il: -0.23648077884364205, bias: 0.7143680078625007}
      stance_knee: {phi_k_st: -0.13144301712675824, dphi_k_st: 0.03113413467267397, bias: 0.11917482104864677}
      swing_knee: {phi_k_sw: 0.08712148436693236, dphi_k_sw: -0.015415739444947337, bias: -0.13638705343810767}
      stance_ankle: {phi_b: -0.01579741794046705, phi_k_st: -0.05811374724686153, phi_a_st: 0.17759529934735463, phi_a_sw: 0.1465800874871076, dphi_t_st: 0.019523446938128616, dphi_il: 0.09733043661643156, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.0631490402014736, bias: -0.41179779353765367}
      swing_ankle: {phi_a_sw: -0.050173381433293, dphi_a_sw: 0.021952340164438557, bias: -0.03420140314443777}
      hip_adduction: {phi_a_st: 0.07136037930496109, dphi_a_st: 0.04950299874472304, phi_roll: -0.03925780585582193, phi_yaw: -0.09864118875267829, phi_add: 0.06833164934900723, dphi_roll: 0.29463979686515585, dphi_yaw: 0.06687492106112479, dphi_add: 0.06147709543426458, bias: 0.14783279115838227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382647552419322, inter_leg: 1.1279930823237814, stance_knee: 1.0087249557878029, swing_knee: 1.0449698414022033, stance_ankle: 0.9606927217762775, swing_ankle: 0.98232640896195, hip_adduction: 1.0343013967154338}
    pd_gains:
      upper_body: {kp: 36.84659646986125, kd: 1.0969909320031561}
      inter_leg: {kp: 28.076145313965775, kd: 0.2561317528304221}
      stance_knee: {kp: 39.60996082794882, kd: 1.2611564317643067}
      swing_knee: {kp: 2.698153865502376, kd: 0.06996361869076874}
      stance_ankle: {kp: 34.42715247485436, kd: 0.47043138891299374}
      swing_ankle: {kp: 6.659680328407846, kd: 0.42637109800548156}
      hip_adduction: {kp: 15.571968014497346, kd: 1.1113083666636372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14277729706380785, phi_a_st: 0.094658775825443, dphi_b: -0.11530064923567719, dphi_k_st: 0.08717191260119528, dphi_k_sw: 0.11508350114475129, dphi_a_st: -0.09357744114515484, bias: -0.2160040670553148}
      inter_leg: {phi_t_st: 0.1580421087750499, phi_il: 0.08057874149579156, phi_k_st: 0.03509704380768362, phi_k_sw: -0.050064191245866, phi_a_st: 0.020844693366839508, dphi_il: -0.24983405600266223, bias: 0.6990131835004837}
      stance_knee: {phi_k_st: -0.1420196907482348, dphi_k_st: 0.0050745808519915125, bias: 0.12819461635922502}
      swing_knee: {phi_k_sw: 0.10139279403629264, dphi_k_sw: -0.018523233253474304, bias: -0.1268675890428565}
      stance_ankle: {phi_b: -0.01547889046125745, phi_k_st: -0.06114525079993416, phi_a_st: 0.15323874347856817, phi_a_sw: 0.14365213134740296, dphi_t_st: 0.02461867952566874, dphi_il: 0.0679597586865104, dphi_k_st: -0.17944119141685808, dphi_a_st: 0.013630951636741176, dphi_a_sw: 0.04586937367612845, bias: -0.404917412397873}
      swing_ankle: {phi_a_sw: -0.07623566998379457, dphi_a_sw: 0.019998012714810998, bias: -0.026071851507145333}
      hip_adduction: {phi_a_st: 0.07712576643181383, dphi_a_st: 0.05601381718006107, phi_roll: -0.03713826608341986, phi_yaw: -0.06749167448309043, phi_add: 0.08762584636955073, dphi_roll: 0.2868083500060785, dphi_yaw: 0.05559934291379432, dphi_add: 0.061504546738849204, bias: 0.16608568143194347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9367263628292383, inter_leg: 1.1377811251939993, stance_knee: 0.9942965856346941, swing_knee: 1.0554607666702938, stance_ankle: 0.9840268627319183, swing_ankle: 0.9888619602856917, hip_adduction: 1.0679078802943485}
    pd_gains:
      upper_body: {kp: 36.85727804918332, kd: 1.0889057726882012}
      inter_leg: {kp: 28.023176594228374, kd: 0.25853210353454076}
      stance_knee: {kp: 39.619633759254825, kd: 1.2773289515296518}
      swing_knee: {kp: 2.677748605882526, kd: 0.0813735140653667}
      stance_ankle: {kp: 34.390596078656834, kd: 0.41965818674783123}
      swing_ankle: {kp: 6.669397553527116, kd: 0.45029242249208135}
      hip_adduction: {kp: 15.586890947921994, kd: 1.0768848650527176}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13268939507392258, phi_a_st: 0.07230865838928383, dphi_b: -0.13929959211014584, dphi_k_st: 0.05812430523511928, dphi_k_sw: 0.11023029553352859, dphi_a_st: -0.07775666103581848, bias: -0.2146971514381209}
      inter_leg: {phi_t_st: 0.14768867892753446, phi_il: 0.055836530650589515, phi_k_st: 0.030018150471143062, phi_k_sw: -0.06764357733738587, phi_a_st: 0.02651730836323515, dphi_il: -0.2419955884318614, bias: 0.708693742780843}
      stance_knee: {phi_k_st: -0.1460200355905815, dphi_k_st: 0.024618228435157496, bias: 0.113125425474436}
      swing_knee: {phi_k_sw: 0.09038819646639903, dphi_k_sw: -0.029101253360190503, bias: -0.123969872410898}
      stance_ankle: {phi_b: -0.019414033814064507, phi_k_st: -0.057961740827260105, phi_a_st: 0.17176881989824663, phi_a_sw: 0.10812905620991296, dphi_t_st: 0.04230498197949968, dphi_il: 0.07326135841215338, dphi_k_st: -0.18581256284176037, dphi_a_st: 0.004987942679800874, dphi_a_sw: 0.05995460616036062, bias: -0.4165803527967556}
      swing_ankle: {phi_a_sw: -0.04542511760482508, dphi_a_sw: 0.06287939526846749, bias: -0.03285551454180914}
      hip_adduction: {phi_a_st: 0.06651531497491617, dphi_a_st: 0.05684950887914386, phi_roll: -0.026081569876169917, phi_yaw: -0.07197275609977223, phi_add: 0.06397621791529774, dphi_roll: 0.3176007718647809, dphi_yaw: 0.07297183072970692, dphi_add: 0.07423938924032618, bias: 0.17794899781524645}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9106145544682577, inter_leg: 1.1279816836846839, stance_knee: 1.035809546834069, swing_knee: 1.0398769623721196, stance_ankle: 1.020506308794499, swing_ankle: 1.0069040403062604, hip_adduction: 1.0494335202466691}
    pd_gains:
      upper_body: {kp: 36.85915941314563, kd: 1.0996953214936038}
      inter_leg: {kp: 28.06644659679967, kd: 0.26223998997328685}
      stance_knee: {kp: 39.61269898671806, kd: 1.2690184845837749}
      swing_knee: {kp: 2.694044137811333, kd: 0.09506461168914643}
      stance_ankle: {kp: 34.44584469717475, kd: 0.4529394114135006}
      swing_ankle: {kp: 6.694600471829081, kd: 0.42953289495838914}
      hip_adduction: {kp: 15.575703290864249, kd: 1.128074351231627}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.144920558516596, phi_a_st: 0.07199832915701905, dphi_b: -0.1253575043140066, dphi_k_st: 0.04125420888212918, dphi_k_sw: 0.10133948642484353, dphi_a_st: -0.06787697538265244, bias: -0.20963446502998612}
      inter_leg: {phi_t_st: 0.1374443996915948, phi_il: 0.07091250580589546, phi_k_st: -0.005582018675885382, phi_k_sw: -0.05419759280483251, phi_a_st: 0.004318040309508629, dphi_il: -0.22530560479191103, bias: 0.7343245905453935}
      stance_knee: {phi_k_st: -0.13147620136814078, dphi_k_st: 0.07024585025312131, bias: 0.11799173394148994}
      swing_knee: {phi_k_sw: 0.08920338803603729, dphi_k_sw: -0.08291802995848307, bias: -0.1403831794117812}
      stance_ankle: {phi_b: -0.008420299538372228, phi_k_st: -0.06183473622679055, phi_a_st: 0.18808638308574965, phi_a_sw: 0.1542572355822162, dphi_t_st: 0.030065029974716058, dphi_il: 0.07562735919011827, dphi_k_st: -0.13976370188901027, dphi_a_st: -0.00327086157896564, dphi_a_sw: 0.06666336958201703, bias: -0.4114253551459688}
      swing_ankle: {phi_a_sw: -0.04322037775914628, dphi_a_sw: 0.017833253945367104, bias: -0.03191067142546424}
      hip_adduction: {phi_a_st: 0.07458092317918319, dphi_a_st: 0.05810052322309308, phi_roll: -0.040504423136254235, phi_yaw: -0.09796965319231368, phi_add: 0.037919121868185406, dphi_roll: 0.29799929444426904, dphi_yaw: 0.06979898979205086, dphi_add: 0.06275964635937666, bias: 0.16925618570448048}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9423033197831108, inter_leg: 1.1445963059620674, stance_knee: 1.0041091427794067, swing_knee: 1.0368957090334139, stance_ankle: 1.020582369493135, swing_ankle: 0.9718744893023227, hip_adduction: 0.993242862796411}
    pd_gains:
      upper_body: {kp: 36.85742240063712, kd: 1.1049948456348038}
      inter_leg: {kp: 28.023973587118533, kd: 0.26554251958557346}
      stance_knee: {kp: 39.591768274421035, kd: 1.265655406030152}
      swing_knee: {kp: 2.6705875173702984, kd: 0.0765304059320222}
      stance_ankle: {kp: 34.39224928580817, kd: 0.4473384070055315}
      swing_ankle: {kp: 6.673006420785863, kd: 0.4472292322793069}
      hip_adduction: {kp: 15.565507276305356, kd: 1.0855017055410725}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13105893623758175, phi_a_st: 0.08258730804536363, dphi_b: -0.11339964990964609, dphi_k_st: 0.04841286499341411, dphi_k_sw: 0.09151347627850367, dphi_a_st: -0.10312264027264041, bias: -0.22679314661945812}
      inter_leg: {phi_t_st: 0.16025947589700462, phi_il: 0.05362496611865838, phi_k_st: 0.03677222376388548, phi_k_sw: -0.04666366292494341, phi_a_st: 0.030590426556728313, dphi_il: -0.2588317690880231, bias: 0.7146772734378872}
      stance_knee: {phi_k_st: -0.14050774926526635, dphi_k_st: 0.023063094918364578, bias: 0.13441600462434491}
      swing_knee: {phi_k_sw: 0.09289874230930598, dphi_k_sw: -0.01844976115164355, bias: -0.12598577964445307}
      stance_ankle: {phi_b: -0.01775381835961414, phi_k_st: -0.06028541644227574, phi_a_st: 0.1657478537440066, phi_a_sw: 0.1138604463955906, dphi_t_st: 0.023073174107619096, dphi_il: 0.06365565729548471, dphi_k_st: -0.16321651236591295, dphi_a_st: 0.01797441490929662, dphi_a_sw: 0.03849212741816656, bias: -0.41204230264429276}
      swing_ankle: {phi_a_sw: -0.05225518401910004, dphi_a_sw: 0.04699184055809071, bias: -0.03282606757799194}
      hip_adduction: {phi_a_st: 0.06188727444013277, dphi_a_st: 0.05807467133439777, phi_roll: -0.0078087179010723805, phi_yaw: -0.07185938555885592, phi_add: 0.04694641993858314, dphi_roll: 0.2742374478719801, dphi_yaw: 0.05105188091516481, dphi_add: 0.06118691139955934, bias: 0.16256574905023913}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9081787854265735, inter_leg: 1.1222325877361277, stance_knee: 0.9969975331543314, swing_knee: 1.0444869103122756, stance_ankle: 0.9923079635444486, swing_ankle: 0.9831546211136115, hip_adduction: 1.0408300750205655}
    pd_gains:
      upper_body: {kp: 36.826151099332776, kd: 1.0804459084527422}
      inter_leg: {kp: 28.07884584132057, kd: 0.27327209448746037}
      stance_knee: {kp: 39.5921929743431, kd: 1.2752746398752297}
      swing_knee: {kp: 2.6853899433321775, kd: 0.09342678386126939}
      stance_ankle: {kp: 34.44420303315064, kd: 0.44276337841522034}
      swing_ankle: {kp: 6.6897141590384015, kd: 0.43740892002960735}
      hip_adduction: {kp: 15.572873331770685, kd: 1.0926840581068509}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13592583837740801, phi_a_st: 0.06430801388555778, dphi_b: -0.11285677860622098, dphi_k_st: 0.048395276547631184, dphi_k_sw: 0.10825730238434113, dphi_a_st: -0.05726312116059014, bias: -0.2255556026180999}
      inter_leg: {phi_t_st: 0.1481524986557362, phi_il: 0.0746341203114446, phi_k_st: 0.011783043194017226, phi_k_sw: -0.04788941553894457, phi_a_st: 0.004248663451961213, dphi_il: -0.2501070925458602, bias: 0.7322031836014243}
      stance_knee: {phi_k_st: -0.10664516455043023, dphi_k_st: 0.061683273071043564, bias: 0.11766608506667477}
      swing_knee: {phi_k_sw: 0.09455637994402107, dphi_k_sw: -0.07874842731848038, bias: -0.1369104111316328}
      stance_ankle: {phi_b: -0.004177818138358637, phi_k_st: -0.05130049762106305, phi_a_st: 0.1882253032787546, phi_a_sw: 0.14962326693640055, dphi_t_st: 0.06143567334610934, dphi_il: 0.07419709536712958, dphi_k_st: -0.15871369114101963, dphi_a_st: -0.025075740187463367, dphi_a_sw: 0.04036809534471745, bias: -0.4041915403646241}
      swing_ankle: {phi_a_sw: -0.09152349669519172, dphi_a_sw: 0.05437435007626563, bias: -0.024737637534442993}
      hip_adduction: {phi_a_st: 0.06500924079256434, dphi_a_st: 0.03786922832023329, phi_roll: -0.04040219054324922, phi_yaw: -0.08823957605086306, phi_add: 0.03507885903682698, dphi_roll: 0.30028677503693496, dphi_yaw: 0.05737230833107954, dphi_add: 0.06645277461590945, bias: 0.161004735614543}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9185295522218008, inter_leg: 1.1334068294159085, stance_knee: 0.975291565089032, swing_knee: 1.0309090201913111, stance_ankle: 1.0047488733267091, swing_ankle: 0.9850305447107067, hip_adduction: 1.0706384549676105}
    pd_gains:
      upper_body: {kp: 36.82961807889654, kd: 1.0846459832079638}
      inter_leg: {kp: 28.097762808212227, kd: 0.248589372654161}
      stance_knee: {kp: 39.58795301621015, kd: 1.2949935160375414}
      swing_knee: {kp: 2.6910618335497154, kd: 0.06906494466550457}
      stance_ankle: {kp: 34.413719126662535, kd: 0.4669178442835623}
      swing_ankle: {kp: 6.67257172577268, kd: 0.4473993978271855}
      hip_adduction: {kp: 15.564831173786782, kd: 1.092689933230303}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13269046063147505, phi_a_st: 0.07380070758616726, dphi_b: -0.11714200740090855, dphi_k_st: 0.06893168252351904, dphi_k_sw: 0.10620221067311086, dphi_a_st: -0.06749303236882986, bias: -0.21360259295530432}
      inter_leg: {phi_t_st: 0.15575030068525897, phi_il: 0.06568582878919232, phi_k_st: 0.011823002002996637, phi_k_sw: -0.07680461505260486, phi_a_st: 0.014450021153697111, dphi_il: -0.28221367874794656, bias: 0.7422001711514046}
      stance_knee: {phi_k_st: -0.11491960895195917, dphi_k_st: 0.06529571722331376, bias: 0.10059183548432697}
      swing_knee: {phi_k_sw: 0.09287431633441223, dphi_k_sw: -0.08221934822039358, bias: -0.08983844574387477}
      stance_ankle: {phi_b: -0.03447896288993047, phi_k_st: -0.05162254207241614, phi_a_st: 0.14708228896174114, phi_a_sw: 0.11900924133589454, dphi_t_st: 0.05837707340538651, dphi_il: 0.06467694528447611, dphi_k_st: -0.19047207731843419, dphi_a_st: -0.007622247076100385, dphi_a_sw: 0.0436959538970121, bias: -0.414669974096112}
      swing_ankle: {phi_a_sw: -0.10107312720631569, dphi_a_sw: 0.04310250120990296, bias: -0.03624224522663661}
      hip_adduction: {phi_a_st: 0.07241706532538097, dphi_a_st: 0.053678271100676654, phi_roll: -0.018170107827742133, phi_yaw: -0.1001196332652903, phi_add: 0.10248117985812454, dphi_roll: 0.29912381718800074, dphi_yaw: 0.06156816323478226, dphi_add: 0.056781362205438446, bias: 0.16494302774129035}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.1301492776410382, stance_knee: 0.9830136345801884, swing_knee: 1.0496192100612844, stance_ankle: 0.959149830025687, swing_ankle: 0.9963881227582853, hip_adduction: 1.0201087682423504}
    pd_gains:
      upper_body: {kp: 36.83182431442006, kd: 1.0780527687496473}
      inter_leg: {kp: 28.06093596148392, kd: 0.26159027609848995}
      stance_knee: {kp: 39.597789636894774, kd: 1.3048880718208529}
      swing_knee: {kp: 2.6823957389930855, kd: 0.08043985297554512}
      stance_ankle: {kp: 34.43940453159281, kd: 0.4522916689258396}
      swing_ankle: {kp: 6.685430950886054, kd: 0.4402277436446623}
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
      upper_body: {phi_b: 0.13007410345995998, phi_a_st: 0.06915260375262357, dphi_b: -0.14630147982564282, dphi_k_st: 0.04855210131595669, dphi_k_sw: 0.1008455547017906, dphi_a_st: -0.09308368224222399, bias: -0.2187341412205123}
      inter_leg: {phi_t_st: 0.15160778226992982, phi_il: 0.06716718762344961, phi_k_st: 0.0072515223721328044, phi_k_sw: -0.058381879600240834, phi_a_st: 0.008369854269617555, dphi_il: -0.23778735819487584, bias: 0.7189140454204551}
      stance_knee: {phi_k_st: -0.12003917755868251, dphi_k_st: 0.0675927934198289, bias: 0.13771186735114427}
      swing_knee: {phi_k_sw: 0.10588116697831973, dphi_k_sw: -0.08432728279941937, bias: -0.12771824112235247}
      stance_ankle: {phi_b: -0.025887138485323882, phi_k_st: -0.048363750883005145, phi_a_st: 0.19517424110431267, phi_a_sw: 0.14296534834047908, dphi_t_st: 0.037703703210430144, dphi_il: 0.0643595182910165, dphi_k_st: -0.1566814118013087, dphi_a_st: -0.0018999853305685975, dphi_a_sw: 0.05328506838801928, bias: -0.40823449500838327}
      swing_ankle: {phi_a_sw: -0.11493351139732057, dphi_a_sw: 0.05450116427709992, bias: -0.017893706871754227}
      hip_adduction: {phi_a_st: 0.02954931673493253, dphi_a_st: 0.06436760885940165, phi_roll: -0.0042355637640058875, phi_yaw: -0.08936467069206375, phi_add: 0.045686123826341955, dphi_roll: 0.29746993795659643, dphi_yaw: 0.05809604558020324, dphi_add: 0.06472872724620678, bias: 0.1940238648684276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9252841126368105, inter_leg: 1.1344876273451197, stance_knee: 0.9854567411077757, swing_knee: 1.0512067798414775, stance_ankle: 0.9899621646319525, swing_ankle: 0.9926876261380674, hip_adduction: 1.0813877625756243}
    pd_gains:
      upper_body: {kp: 36.85282428784784, kd: 1.0979679811989758}
      inter_leg: {kp: 28.07767738160303, kd: 0.27033520386281074}
      stance_knee: {kp: 39.615077868705676, kd: 1.2608987384800445}
      swing_knee: {kp: 2.7008522594965654, kd: 0.07545413493528634}
      stance_ankle: {kp: 34.41343191288468, kd: 0.46145732315507193}
      swing_ankle: {kp: 6.672993219252531, kd: 0.42767894266250633}
      hip_adduction: {kp: 15.586360762880561, kd: 1.1175193682073035}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14076831151257085, phi_a_st: 0.07043086461142899, dphi_b: -0.15077950772237395, dphi_k_st: 0.06190545043193508, dphi_k_sw: 0.09383859609580478, dphi_a_st: -0.053326962478079235, bias: -0.21895841241804498}
      inter_leg: {phi_t_st: 0.15252787439051968, phi_il: 0.08117123113722659, phi_k_st: 0.006524449824352498, phi_k_sw: -0.06885687960978033, phi_a_st: 0.024131873370577414, dphi_il: -0.25020571832865646, bias: 0.7219611116147491}
      stance_knee: {phi_k_st: -0.1411882073367351, dphi_k_st: 0.0022145191505537924, bias: 0.11325438049562851}
      swing_knee: {phi_k_sw: 0.08612073524652519, dphi_k_sw: -0.01831461213518003, bias: -0.09892493283193454}
      stance_ankle: {phi_b: -0.013845426586575185, phi_k_st: -0.03831299877428088, phi_a_st: 0.1556855173560675, phi_a_sw: 0.12809626269363303, dphi_t_st: 0.05890414972950073, dphi_il: 0.05586348586967449, dphi_k_st: -0.14394603451586357, dphi_a_st: 0.003342297120524298, dphi_a_sw: 0.0709530347811272, bias: -0.4147868047964443}
      swing_ankle: {phi_a_sw: -0.0828482087791811, dphi_a_sw: 0.07302012594544993, bias: -0.014550130404660027}
      hip_adduction: {phi_a_st: 0.07468853053227911, dphi_a_st: 0.04972400485550785, phi_roll: -0.005291188117072691, phi_yaw: -0.07491384150139753, phi_add: 0.08470989034158222, dphi_roll: 0.2988022097903061, dphi_yaw: 0.07006212170355011, dphi_add: 0.05980255341358912, bias: 0.17086333882198126}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9157016952203999, inter_leg: 1.1234066653220545, stance_knee: 1.0110874949762167, swing_knee: 1.0518388502185618, stance_ankle: 1.018904486279435, swing_ankle: 0.9857286013688548, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.103160975915329}
      inter_leg: {kp: 28.06305606008289, kd: 0.2525146301293766}
      stance_knee: {kp: 39.614964324633114, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.08157582586153207}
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
      upper_body: {phi_b: 0.13157553472916128, phi_a_st: 0.07074141316363794, dphi_b: -0.15172383136201611, dphi_k_st: 0.05248838543266782, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.06307939917755591, bias: -0.21186560668777818}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.052438163292701796, phi_k_st: 0.03464034277837244, phi_k_sw: -0.052559538419461024, phi_a_st: 0.030857673440857162, dphi_il: -0.2298330958007726, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.06833330852320284, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.08993107718555496, dphi_k_sw: -0.07453452725802313, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.007461997881931358, phi_k_st: -0.05497725261627579, phi_a_st: 0.16691182256594303, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03297734786313355, dphi_il: 0.07546686542777185, dphi_k_st: -0.16092468833617118, dphi_a_st: -0.007666006400180701, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.05305046926987483, dphi_a_sw: 0.0291547907788878, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.06404651586493562, phi_roll: -0.0374281148429611, phi_yaw: -0.09686237763588385, phi_add: 0.03767508315455115, dphi_roll: 0.30446155016364207, dphi_yaw: 0.05507384177411035, dphi_add: 0.05923548874099675, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380674029073031, inter_leg: 1.1223233437166722, stance_knee: 1.008843165524432, swing_knee: 1.04782405389603, stance_ankle: 1.0132984964353402, swing_ankle: 0.9741296237442898, hip_adduction: 1.0121762235755072}
    pd_gains:
      upper_body: {kp: 36.829624418622345, kd: 1.0995579255784385}
      inter_leg: {kp: 28.091112390424147, kd: 0.27179125244410346}
      stance_knee: {kp: 39.62508609367178, kd: 1.295040256946789}
      swing_knee: {kp: 2.693178515516316, kd: 0.08274812043484232}
      stance_ankle: {kp: 34.39528024525275, kd: 0.453963120228915}
      swing_ankle: {kp: 6.662416563018971, kd: 0.4331282018966745}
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
      upper_body: {phi_b: 0.13329857568949133, phi_a_st: 0.08889479298125477, dphi_b: -0.14961722192661928, dphi_k_st: 0.0665550026650997, dphi_k_sw: 0.09793109207117993, dphi_a_st: -0.08785669191749478, bias: -0.22352103373324952}
      inter_leg: {phi_t_st: 0.1492143603274471, phi_il: 0.06289051015375217, phi_k_st: 0.00949984092797805, phi_k_sw: -0.06321913709979513, phi_a_st: 0.003155823951546113, dphi_il: -0.24330314947427872, bias: 0.7292014591067117}
      stance_knee: {phi_k_st: -0.12537556787913065, dphi_k_st: 0.02489290538600527, bias: 0.1201206457572307}
      swing_knee: {phi_k_sw: 0.09337800543088676, dphi_k_sw: -0.018646096993449744, bias: -0.0838495266160645}
      stance_ankle: {phi_b: -0.027611443383551818, phi_k_st: -0.06015237432220046, phi_a_st: 0.1954105469570285, phi_a_sw: 0.12813830337884294, dphi_t_st: 0.054407926840774876, dphi_il: 0.056455443612224036, dphi_k_st: -0.15340559456148653, dphi_a_st: -0.002927140686029315, dphi_a_sw: 0.05048796662657802, bias: -0.41013113539592433}
      swing_ankle: {phi_a_sw: -0.054510894094950205, dphi_a_sw: 0.02630248119633661, bias: -0.03268372395291053}
      hip_adduction: {phi_a_st: 0.05968109198212208, dphi_a_st: 0.12223256812915029, phi_roll: -0.010053164396886666, phi_yaw: -0.07527609933316093, phi_add: 0.11535062638163951, dphi_roll: 0.30748449484975504, dphi_yaw: 0.06972399661707372, dphi_add: 0.06404456280932314, bias: 0.1768619695672815}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9331873273574272, inter_leg: 1.135733930502148, stance_knee: 0.9922299324986427, swing_knee: 1.0559900024350404, stance_ankle: 1.0073104435623417, swing_ankle: 0.9859332324840102, hip_adduction: 1.0335170019154232}
    pd_gains:
      upper_body: {kp: 36.8483429368576, kd: 1.1055817788684719}
      inter_leg: {kp: 28.080295724784854, kd: 0.25495996385172814}
      stance_knee: {kp: 39.6079330256734, kd: 1.2633801050235713}
      swing_knee: {kp: 2.691072116565144, kd: 0.07139968735023806}
      stance_ankle: {kp: 34.45980852457801, kd: 0.42874564188877873}
      swing_ankle: {kp: 6.683950784581136, kd: 0.43315257779496386}
      hip_adduction: {kp: 15.57920343712363, kd: 1.1127045097139914}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11953989005342586, phi_a_st: 0.07201605545150586, dphi_b: -0.12603147581434387, dphi_k_st: 0.06998197201547565, dphi_k_sw: 0.10416882616369823, dphi_a_st: -0.0778108960131852, bias: -0.2107188297954525}
      inter_leg: {phi_t_st: 0.15029303063860525, phi_il: 0.07547193635894911, phi_k_st: 0.010760628252018734, phi_k_sw: -0.05885161361094388, phi_a_st: -0.009832865684963782, dphi_il: -0.2972911665222797, bias: 0.7280845531379457}
      stance_knee: {phi_k_st: -0.12224167960520507, dphi_k_st: 0.0216660011213884, bias: 0.11122058855417465}
      swing_knee: {phi_k_sw: 0.07214260779001916, dphi_k_sw: -0.0794757871699607, bias: -0.1271568838595944}
      stance_ankle: {phi_b: -0.023659237850399542, phi_k_st: -0.03936765169870164, phi_a_st: 0.1635885744549654, phi_a_sw: 0.11613394540775898, dphi_t_st: 0.02979061288123259, dphi_il: 0.06508260024399223, dphi_k_st: -0.18770108308212782, dphi_a_st: -0.0019662596752182257, dphi_a_sw: 0.05707930572225985, bias: -0.41008862186808487}
      swing_ankle: {phi_a_sw: -0.036359693921085734, dphi_a_sw: 0.01828705558789766, bias: -0.021187786805871554}
      hip_adduction: {phi_a_st: 0.06138385614480348, dphi_a_st: 0.07963681460873441, phi_roll: -0.008454532326668658, phi_yaw: -0.0989766848489601, phi_add: 0.0994279528487948, dphi_roll: 0.28758555995664103, dphi_yaw: 0.06836067036073301, dphi_add: 0.03323040771384298, bias: 0.17439368198498476}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9306012709364657, inter_leg: 1.1359777149869172, stance_knee: 1.0118075507905702, swing_knee: 1.0341887586783445, stance_ankle: 1.022856383275271, swing_ankle: 0.9858411563103379, hip_adduction: 0.9879635747473641}
    pd_gains:
      upper_body: {kp: 36.869420312251684, kd: 1.1095383784154365}
      inter_leg: {kp: 28.08524826459443, kd: 0.22991572584683306}
      stance_knee: {kp: 39.6029052279487, kd: 1.2717361669469716}
      swing_knee: {kp: 2.6789923698466485, kd: 0.08030218813685763}
      stance_ankle: {kp: 34.38480780000233, kd: 0.45185411908202916}
      swing_ankle: {kp: 6.686707853137406, kd: 0.4545099377887343}
      hip_adduction: {kp: 15.610322823109078, kd: 1.0913208347260435}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13241839403273828, phi_a_st: 0.0820115530839999, dphi_b: -0.13292483974711375, dphi_k_st: 0.06538149131938711, dphi_k_sw: 0.10469756330206371, dphi_a_st: -0.09578961468514688, bias: -0.21508783279228122}
      inter_leg: {phi_t_st: 0.13515844402752408, phi_il: 0.06474986145554835, phi_k_st: 0.043456556819359914, phi_k_sw: -0.05008506057852811, phi_a_st: 0.015428180379341069, dphi_il: -0.24849114824120072, bias: 0.7047455431514601}
      stance_knee: {phi_k_st: -0.13159060471684816, dphi_k_st: 0.01789467411349571, bias: 0.13518060570178286}
      swing_knee: {phi_k_sw: 0.10298975665140168, dphi_k_sw: -0.0005293205443461547, bias: -0.09287290957616251}
      stance_ankle: {phi_b: -0.014591512386726862, phi_k_st: -0.08245368659553345, phi_a_st: 0.18336414765099382, phi_a_sw: 0.15400995331477615, dphi_t_st: 0.030684075479244212, dphi_il: 0.08500632219003644, dphi_k_st: -0.18707929739472995, dphi_a_st: -0.01315004779719079, dphi_a_sw: 0.05609430637864953, bias: -0.39636841894629793}
      swing_ankle: {phi_a_sw: -0.04677509937000794, dphi_a_sw: 0.01238358940622341, bias: -0.04223260133112228}
      hip_adduction: {phi_a_st: 0.07108918938794391, dphi_a_st: 0.046822333694564476, phi_roll: -0.03691673340404185, phi_yaw: -0.09430066449972148, phi_add: 0.06906556508226745, dphi_roll: 0.27969274901887853, dphi_yaw: 0.08177458788937465, dphi_add: 0.06482360751182935, bias: 0.14507046847596672}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9073952699877893, inter_leg: 1.1396124248082, stance_knee: 0.9996487330837682, swing_knee: 1.0745409327381552, stance_ankle: 0.9852592398532473, swing_ankle: 0.9981671948956762, hip_adduction: 1.043402045586372}
    pd_gains:
      upper_body: {kp: 36.84919053794217, kd: 1.108146780313577}
      inter_leg: {kp: 28.089182285906972, kd: 0.2922009399447281}
      stance_knee: {kp: 39.608305232838106, kd: 1.2811653438653976}
      swing_knee: {kp: 2.7112811241070216, kd: 0.08997061824481951}
      stance_ankle: {kp: 34.44363011634861, kd: 0.44722016105667817}
      swing_ankle: {kp: 6.690876881274233, kd: 0.4320985149988489}
      hip_adduction: {kp: 15.592682432880771, kd: 1.0499433897112527}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13802592402147856, phi_a_st: 0.09225069963020203, dphi_b: -0.15179599540473887, dphi_k_st: 0.08355582127189752, dphi_k_sw: 0.0761981881065372, dphi_a_st: -0.0642048750062422, bias: -0.24672187310340984}
      inter_leg: {phi_t_st: 0.140087030298395, phi_il: 0.0605269792252612, phi_k_st: 0.014861651497299181, phi_k_sw: -0.04852242846017312, phi_a_st: 0.028049035918786873, dphi_il: -0.25410477829652695, bias: 0.7260628468231825}
      stance_knee: {phi_k_st: -0.11513142311852023, dphi_k_st: 0.06760193222174501, bias: 0.11474664325519149}
      swing_knee: {phi_k_sw: 0.08565137336487412, dphi_k_sw: -0.07917007096557738, bias: -0.13496464310376544}
      stance_ankle: {phi_b: -0.014832745065394778, phi_k_st: -0.05035143459179746, phi_a_st: 0.1741705202098443, phi_a_sw: 0.1433403200609321, dphi_t_st: 0.039026608250837175, dphi_il: 0.07338492976095136, dphi_k_st: -0.16336183732351817, dphi_a_st: -0.01644742708947326, dphi_a_sw: 0.04143783845332062, bias: -0.40979260363478603}
      swing_ankle: {phi_a_sw: -0.03783834913453587, dphi_a_sw: 0.015487510659951418, bias: -0.01918914400351745}
      hip_adduction: {phi_a_st: 0.038603919390338554, dphi_a_st: 0.03626373640713944, phi_roll: -0.041895821076582476, phi_yaw: -0.08423381136977261, phi_add: 0.09473979720344212, dphi_roll: 0.2645496594612229, dphi_yaw: 0.05236014507775544, dphi_add: 0.04542611482997895, bias: 0.16802097679977274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9147474163127816, inter_leg: 1.1099420985827158, stance_knee: 1.0259127521065425, swing_knee: 1.0408386614973533, stance_ankle: 1.0176463914504303, swing_ankle: 0.9824120044566168, hip_adduction: 1.0379321950341753}
    pd_gains:
      upper_body: {kp: 36.85748524697798, kd: 1.1018749951834037}
      inter_leg: {kp: 28.062652917482158, kd: 0.2518575817519235}
      stance_knee: {kp: 39.642854107272434, kd: 1.257924980591582}
      swing_knee: {kp: 2.6769938432698868, kd: 0.06159589902368355}
      stance_ankle: {kp: 34.43998163590997, kd: 0.449996634604278}
      swing_ankle: {kp: 6.691587051243334, kd: 0.4426067591923965}
      hip_adduction: {kp: 15.583001715995897, kd: 1.104386614294401}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12163985046192893, phi_a_st: 0.09359698125905469, dphi_b: -0.11815021283657029, dphi_k_st: 0.0624187539844658, dphi_k_sw: 0.0984658360605496, dphi_a_st: -0.09254917109584501, bias: -0.23278474264124618}
      inter_leg: {phi_t_st: 0.15282681988104194, phi_il: 0.05610350651099199, phi_k_st: 0.040997856805930294, phi_k_sw: -0.05711550537043362, phi_a_st: 0.00737466444083113, dphi_il: -0.23399718041052336, bias: 0.7287847786980197}
      stance_knee: {phi_k_st: -0.1332869874250125, dphi_k_st: 0.06568545082862097, bias: 0.11036031365972325}
      swing_knee: {phi_k_sw: 0.09334156740426995, dphi_k_sw: -0.07797107150476504, bias: -0.08156725244926659}
      stance_ankle: {phi_b: -0.03414635184114873, phi_k_st: -0.05621518754560396, phi_a_st: 0.13778136642641498, phi_a_sw: 0.14346995728833106, dphi_t_st: 0.03556769421666866, dphi_il: 0.061418441730567035, dphi_k_st: -0.15776164903676898, dphi_a_st: -0.007472057701655807, dphi_a_sw: 0.04894175719807446, bias: -0.40309649093879}
      swing_ankle: {phi_a_sw: -0.05778283518419904, dphi_a_sw: 0.027586757199989202, bias: -0.02898084348614502}
      hip_adduction: {phi_a_st: 0.08159715315495115, dphi_a_st: 0.08704341988930193, phi_roll: -0.024077540052871105, phi_yaw: -0.10123091233016353, phi_add: 0.05536915776565474, dphi_roll: 0.25859271359526537, dphi_yaw: 0.06043929020132401, dphi_add: 0.049076751377734915, bias: 0.1731761687777233}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9338769407816075, inter_leg: 1.135154399436001, stance_knee: 1.0131655624289322, swing_knee: 1.037417409388935, stance_ankle: 0.9975941341541948, swing_ankle: 0.9610373772358872, hip_adduction: 1.0143433517105322}
    pd_gains:
      upper_body: {kp: 36.848522541757745, kd: 1.1092740302004438}
      inter_leg: {kp: 28.08461601778077, kd: 0.2558474734972225}
      stance_knee: {kp: 39.59488266765614, kd: 1.2672866129803841}
      swing_knee: {kp: 2.6860626378777765, kd: 0.06515705703278102}
      stance_ankle: {kp: 34.42558241222601, kd: 0.4555297673624151}
      swing_ankle: {kp: 6.674520123620708, kd: 0.43260845567723427}
      hip_adduction: {kp: 15.56874691446846, kd: 1.0975713120938688}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1304208511224333, phi_a_st: 0.08577056359282158, dphi_b: -0.12058384696482576, dphi_k_st: 0.05590362606828599, dphi_k_sw: 0.1034999826530269, dphi_a_st: -0.06413576008690049, bias: -0.22473591193289721}
      inter_leg: {phi_t_st: 0.14149804546972156, phi_il: 0.06804749264903587, phi_k_st: 0.0007439823495726727, phi_k_sw: -0.08072328043373872, phi_a_st: 0.01618179144176595, dphi_il: -0.2586247106264872, bias: 0.7120427121930365}
      stance_knee: {phi_k_st: -0.12415761529175143, dphi_k_st: 0.005657371772019186, bias: 0.11370490122229815}
      swing_knee: {phi_k_sw: 0.11125091163170263, dphi_k_sw: -0.052633458354608365, bias: -0.08874059403530349}
      stance_ankle: {phi_b: -0.03362593622739554, phi_k_st: -0.06375471099286047, phi_a_st: 0.14929568371072746, phi_a_sw: 0.12763919239938246, dphi_t_st: 0.06980394018253773, dphi_il: 0.09119821566540785, dphi_k_st: -0.15149712534489349, dphi_a_st: -0.027671057627401165, dphi_a_sw: 0.05249200477155346, bias: -0.4213303614696617}
      swing_ankle: {phi_a_sw: -0.09560185675730458, dphi_a_sw: 0.04901230039377404, bias: -0.015858116130951203}
      hip_adduction: {phi_a_st: 0.0821606755224226, dphi_a_st: 0.04246814915640014, phi_roll: -0.009552894304649034, phi_yaw: -0.0901448725763749, phi_add: 0.12018455261148366, dphi_roll: 0.29707921624473826, dphi_yaw: 0.06828093294323258, dphi_add: 0.059960124481561045, bias: 0.17197529794105162}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9375440241668529, inter_leg: 1.1318025635120612, stance_knee: 1.0026040345214864, swing_knee: 1.0764929337031788, stance_ankle: 0.9606341624468678, swing_ankle: 0.9825150907700807, hip_adduction: 0.9977012853775364}
    pd_gains:
      upper_body: {kp: 36.8296507995327, kd: 1.083651061687535}
      inter_leg: {kp: 28.009322545911402, kd: 0.25004667726912805}
      stance_knee: {kp: 39.64220213892612, kd: 1.2659594030256176}
      swing_knee: {kp: 2.68046594104959, kd: 0.07343405743151056}
      stance_ankle: {kp: 34.42998521490989, kd: 0.4561209482662865}
      swing_ankle: {kp: 6.656518545678922, kd: 0.442423028542425}
      hip_adduction: {kp: 15.565277954848845, kd: 1.0804148412705081}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1188178942880281, phi_a_st: 0.09459844580589813, dphi_b: -0.10596939717871909, dphi_k_st: 0.09232252093401935, dphi_k_sw: 0.09970001556344656, dphi_a_st: -0.10142832683372101, bias: -0.24121082674551578}
      inter_leg: {phi_t_st: 0.1621462064264149, phi_il: 0.06264009672500853, phi_k_st: -0.003186405159800467, phi_k_sw: -0.06683233659122137, phi_a_st: 0.02469335297554126, dphi_il: -0.23525182129393962, bias: 0.7100835461125592}
      stance_knee: {phi_k_st: -0.12579342245913655, dphi_k_st: -0.004294624783364452, bias: 0.13504238108464708}
      swing_knee: {phi_k_sw: 0.09985540993119683, dphi_k_sw: -0.09039660909188085, bias: -0.12522506357927968}
      stance_ankle: {phi_b: -0.017242998236451416, phi_k_st: -0.07083182045408071, phi_a_st: 0.17632899329651805, phi_a_sw: 0.13251141868191638, dphi_t_st: 0.02622587552802257, dphi_il: 0.06132985435546114, dphi_k_st: -0.16625618375896367, dphi_a_st: 0.014347783774127647, dphi_a_sw: 0.03807519153539966, bias: -0.4055513151582997}
      swing_ankle: {phi_a_sw: -0.11135431189397438, dphi_a_sw: 0.03906078537366403, bias: -0.02503570075887605}
      hip_adduction: {phi_a_st: 0.028774867858528102, dphi_a_st: 0.12093488656539272, phi_roll: -0.011982232258926171, phi_yaw: -0.062399970290267365, phi_add: 0.10840573433804604, dphi_roll: 0.32220363678986036, dphi_yaw: 0.06259728562974888, dphi_add: 0.057098020439059066, bias: 0.16461708159274688}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341559472728628, inter_leg: 1.1375758579938862, stance_knee: 1.0116664669461932, swing_knee: 1.0313156061310915, stance_ankle: 1.0130094629441988, swing_ankle: 0.9869250006039492, hip_adduction: 1.0004756235068808}
    pd_gains:
      upper_body: {kp: 36.85606361925241, kd: 1.097407925112614}
      inter_leg: {kp: 28.036259517547553, kd: 0.25477420493511643}
      stance_knee: {kp: 39.6275738242774, kd: 1.2771058865687694}
      swing_knee: {kp: 2.667585516435493, kd: 0.08311663343230064}
      stance_ankle: {kp: 34.3909536507206, kd: 0.4493852926296838}
      swing_ankle: {kp: 6.683445961300708, kd: 0.41867632955005263}
      hip_adduction: {kp: 15.624657542334141, kd: 1.1067403653724504}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1412863971300694, phi_a_st: 0.06433587250908106, dphi_b: -0.12398271296308666, dphi_k_st: 0.06029071203879986, dphi_k_sw: 0.10612625560864568, dphi_a_st: -0.08846376461837552, bias: -0.2054622408691055}
      inter_leg: {phi_t_st: 0.13971862232753426, phi_il: 0.05509826694987323, phi_k_st: 0.01488184823962647, phi_k_sw: -0.07339535029832668, phi_a_st: 0.009599460668668614, dphi_il: -0.2560575856165058, bias: 0.7229052876604659}
      stance_knee: {phi_k_st: -0.13539499116749112, dphi_k_st: 0.032846422281078605, bias: 0.13062754757387723}
      swing_knee: {phi_k_sw: 0.08797338685327533, dphi_k_sw: -0.015787143856351105, bias: -0.0795413804592651}
      stance_ankle: {phi_b: -0.011796026624010233, phi_k_st: -0.06959014852988384, phi_a_st: 0.16844121782925392, phi_a_sw: 0.14993229925877913, dphi_t_st: 0.011634489660358632, dphi_il: 0.07534298070847911, dphi_k_st: -0.19314550414572862, dphi_a_st: -0.0034901204971775302, dphi_a_sw: 0.07624578489146891, bias: -0.40161673973052814}
      swing_ankle: {phi_a_sw: -0.05107512101720128, dphi_a_sw: 0.027525289836818373, bias: -0.033474754102136475}
      hip_adduction: {phi_a_st: 0.0781682447387609, dphi_a_st: 0.058171975499154094, phi_roll: -0.03674483998916788, phi_yaw: -0.0996508741736934, phi_add: 0.05773409653098045, dphi_roll: 0.29547553482153477, dphi_yaw: 0.05824875865202969, dphi_add: 0.07130863010945226, bias: 0.1773349118573931}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296224205458902, inter_leg: 1.1325947635251037, stance_knee: 1.0142972404768784, swing_knee: 1.0473074842543146, stance_ankle: 0.9616001553191958, swing_ankle: 0.9592968123147388, hip_adduction: 0.9946639643881771}
    pd_gains:
      upper_body: {kp: 36.84990602886095, kd: 1.103917671187068}
      inter_leg: {kp: 28.017926277183452, kd: 0.25981203745520115}
      stance_knee: {kp: 39.63824440816246, kd: 1.2643566558230026}
      swing_knee: {kp: 2.6843831624063372, kd: 0.06680944689130928}
      stance_ankle: {kp: 34.42975221117942, kd: 0.4566572348105675}
      swing_ankle: {kp: 6.655622957804045, kd: 0.4393521925019331}
      hip_adduction: {kp: 15.564587285965834, kd: 1.0864881563974975}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12542318335774777, phi_a_st: 0.06881109637251678, dphi_b: -0.12174082060882412, dphi_k_st: 0.04094504470177191, dphi_k_sw: 0.0967515001941399, dphi_a_st: -0.08976385212709148, bias: -0.2192269572637682}
      inter_leg: {phi_t_st: 0.15789675294872593, phi_il: 0.05257218271550021, phi_k_st: 0.029910088246450504, phi_k_sw: -0.04675052325291534, phi_a_st: 0.009655675813354903, dphi_il: -0.25016250126886724, bias: 0.7038782187311236}
      stance_knee: {phi_k_st: -0.11562691905066197, dphi_k_st: 0.006617155448800138, bias: 0.13504304010244964}
      swing_knee: {phi_k_sw: 0.09845816696783069, dphi_k_sw: -0.020311880995087732, bias: -0.12159025526804416}
      stance_ankle: {phi_b: -0.021687775938127037, phi_k_st: -0.05766328757606984, phi_a_st: 0.16568421036406752, phi_a_sw: 0.1402314974218805, dphi_t_st: 0.023521917348625385, dphi_il: 0.09055965008298966, dphi_k_st: -0.15724732954396498, dphi_a_st: 0.012340660189712818, dphi_a_sw: 0.04315578498114321, bias: -0.4154468897311287}
      swing_ankle: {phi_a_sw: -0.039812882482350855, dphi_a_sw: 0.05648767948070626, bias: -0.03825691968129285}
      hip_adduction: {phi_a_st: 0.08109419523411304, dphi_a_st: 0.05161831411160308, phi_roll: -0.007193814715566839, phi_yaw: -0.07193370638658422, phi_add: 0.06571874495356468, dphi_roll: 0.2894466087689138, dphi_yaw: 0.06657678096873676, dphi_add: 0.056356574494018756, bias: 0.16350414207374778}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9512630299132974, inter_leg: 1.1412912359490477, stance_knee: 1.008901002843952, swing_knee: 1.05942550892969, stance_ankle: 0.9661844252327297, swing_ankle: 0.9555287082451193, hip_adduction: 1.0126774496247906}
    pd_gains:
      upper_body: {kp: 36.83834963658077, kd: 1.0740250850058695}
      inter_leg: {kp: 28.088262610792857, kd: 0.2690282586261956}
      stance_knee: {kp: 39.665170316671734, kd: 1.2703971011673951}
      swing_knee: {kp: 2.684049203186644, kd: 0.07967805276210567}
      stance_ankle: {kp: 34.43025374390847, kd: 0.4414657970625367}
      swing_ankle: {kp: 6.70095491557262, kd: 0.43258524298684237}
      hip_adduction: {kp: 15.623168269943966, kd: 1.0719728954871726}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12762619040937315, phi_a_st: 0.05631903312368249, dphi_b: -0.1361578430851573, dphi_k_st: 0.046620648523833234, dphi_k_sw: 0.10094611187324318, dphi_a_st: -0.06802805105121373, bias: -0.2429324101469417}
      inter_leg: {phi_t_st: 0.14811558571812772, phi_il: 0.07743141494500534, phi_k_st: 0.015933533521702556, phi_k_sw: -0.040747404850019264, phi_a_st: 0.031165345580954306, dphi_il: -0.26403216091923226, bias: 0.7237216483718569}
      stance_knee: {phi_k_st: -0.14171398822653278, dphi_k_st: 0.029010396602939883, bias: 0.12180967029197678}
      swing_knee: {phi_k_sw: 0.08803868540064871, dphi_k_sw: -0.0616279535148968, bias: -0.07430475198325756}
      stance_ankle: {phi_b: -0.04415272351296214, phi_k_st: -0.04972061155984094, phi_a_st: 0.17068518929131699, phi_a_sw: 0.1362574950581551, dphi_t_st: 0.05052528407295653, dphi_il: 0.05781781299518449, dphi_k_st: -0.11532629104776894, dphi_a_st: -0.01766294583653368, dphi_a_sw: 0.04083914473132649, bias: -0.4045248882714023}
      swing_ankle: {phi_a_sw: -0.037803168217227304, dphi_a_sw: 0.019063088639286845, bias: -0.015466677639675092}
      hip_adduction: {phi_a_st: 0.07405601578128755, dphi_a_st: 0.05548527795309935, phi_roll: -0.016897440888039607, phi_yaw: -0.07304240254367414, phi_add: 0.07503143115593275, dphi_roll: 0.25609009640917335, dphi_yaw: 0.07284621083792218, dphi_add: 0.06267696988077787, bias: 0.16790566351153105}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9500598259346621, inter_leg: 1.130934011214379, stance_knee: 1.0135561405790412, swing_knee: 1.0677681567769932, stance_ankle: 1.0177732401013448, swing_ankle: 0.9956756793818404, hip_adduction: 0.9948824635150719}
    pd_gains:
      upper_body: {kp: 36.83685210205897, kd: 1.1105809703948706}
      inter_leg: {kp: 28.02283768398897, kd: 0.24787703722795315}
      stance_knee: {kp: 39.6084144829565, kd: 1.2800883542029058}
      swing_knee: {kp: 2.6940361958838177, kd: 0.08972118494688368}
      stance_ankle: {kp: 34.38850403052935, kd: 0.44500157530920315}
      swing_ankle: {kp: 6.669084735401472, kd: 0.42242410855780377}
      hip_adduction: {kp: 15.618590545767088, kd: 1.1006295205433905}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1364544409876922, phi_a_st: 0.055896778798603726, dphi_b: -0.1492167006556397, dphi_k_st: 0.061412888518002924, dphi_k_sw: 0.09967251484454916, dphi_a_st: -0.09161434187328898, bias: -0.21773555161016897}
      inter_leg: {phi_t_st: 0.1482003638762665, phi_il: 0.0734320520292489, phi_k_st: 0.02125565397986529, phi_k_sw: -0.06888025000615416, phi_a_st: 0.03603132188506193, dphi_il: -0.24579281240193754, bias: 0.7062514666458467}
      stance_knee: {phi_k_st: -0.12490153742694729, dphi_k_st: 0.026301265585384568, bias: 0.11590123404236477}
      swing_knee: {phi_k_sw: 0.08564468036345721, dphi_k_sw: -0.013122152943384188, bias: -0.0830988069846451}
      stance_ankle: {phi_b: -0.018113139033693566, phi_k_st: -0.06537608604842961, phi_a_st: 0.17167100690690115, phi_a_sw: 0.13621539956232068, dphi_t_st: 0.047004747170785635, dphi_il: 0.07434392350940189, dphi_k_st: -0.15631312311102036, dphi_a_st: 0.0004693680980547561, dphi_a_sw: 0.041750551069981406, bias: -0.4121678023379744}
      swing_ankle: {phi_a_sw: -0.04059006976232561, dphi_a_sw: 0.023625488875228095, bias: -0.032554481440591705}
      hip_adduction: {phi_a_st: 0.07091339287218086, dphi_a_st: 0.06914247748768543, phi_roll: -0.011257769964822644, phi_yaw: -0.08271160379072469, phi_add: 0.06360487651105098, dphi_roll: 0.2836957273776945, dphi_yaw: 0.0639643199983737, dphi_add: 0.06024097204469309, bias: 0.1720093089644148}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9354760569288957, inter_leg: 1.1542342532793957, stance_knee: 0.999916931007007, swing_knee: 1.049972930066186, stance_ankle: 0.979225557909232, swing_ankle: 0.978236650301584, hip_adduction: 1.0091639893640714}
    pd_gains:
      upper_body: {kp: 36.838534795796555, kd: 1.1089578177945907}
      inter_leg: {kp: 28.03009550918402, kd: 0.2498250882475812}
      stance_knee: {kp: 39.64199388268916, kd: 1.2676807988215848}
      swing_knee: {kp: 2.702806268679681, kd: 0.06681569721269812}
      stance_ankle: {kp: 34.425221768297284, kd: 0.4382444534106583}
      swing_ankle: {kp: 6.714186280213978, kd: 0.41451208552509}
      hip_adduction: {kp: 15.576908008383226, kd: 1.0623190589443041}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15391909448955457, phi_a_st: 0.07277073895438393, dphi_b: -0.14644683135709896, dphi_k_st: 0.06815884333643378, dphi_k_sw: 0.08017182845779056, dphi_a_st: -0.06975669960522207, bias: -0.21456709728524068}
      inter_leg: {phi_t_st: 0.14559430875621118, phi_il: 0.08395197275486928, phi_k_st: 0.033099629511163256, phi_k_sw: -0.05722706682762051, phi_a_st: 0.01680625427960418, dphi_il: -0.2546154173759399, bias: 0.7118844481071261}
      stance_knee: {phi_k_st: -0.11918772003825077, dphi_k_st: -0.0037569332643241776, bias: 0.1328766986149918}
      swing_knee: {phi_k_sw: 0.10080590913457799, dphi_k_sw: -0.045402392311743325, bias: -0.11398209280076145}
      stance_ankle: {phi_b: -0.028550848359690018, phi_k_st: -0.060435322821683124, phi_a_st: 0.16877658109406501, phi_a_sw: 0.14363554625659217, dphi_t_st: 0.021194152695340113, dphi_il: 0.08809345125103589, dphi_k_st: -0.1729442158045782, dphi_a_st: 0.012168674307421301, dphi_a_sw: 0.04947124406299956, bias: -0.4044499999235508}
      swing_ankle: {phi_a_sw: -0.03185872594591554, dphi_a_sw: 0.04645193140417875, bias: -0.03230277388995387}
      hip_adduction: {phi_a_st: 0.0722909539804952, dphi_a_st: 0.042890373527839816, phi_roll: -0.01958504791417502, phi_yaw: -0.08839237272776129, phi_add: 0.06936006546807441, dphi_roll: 0.2585532959242508, dphi_yaw: 0.06796244074572527, dphi_add: 0.04712769245825663, bias: 0.17087052184750492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360815495068255, inter_leg: 1.1377978872797334, stance_knee: 1.0058620600257098, swing_knee: 1.0259794220872802, stance_ankle: 1.0032282226463436, swing_ankle: 0.9845687267855722, hip_adduction: 0.9975876415214401}
    pd_gains:
      upper_body: {kp: 36.83848353905734, kd: 1.0936657498796751}
      inter_leg: {kp: 28.085405400333613, kd: 0.24939962386433417}
      stance_knee: {kp: 39.59444380847418, kd: 1.2577015679396}
      swing_knee: {kp: 2.6952874826294684, kd: 0.07108046147212226}
      stance_ankle: {kp: 34.3867483702213, kd: 0.44479819361896616}
      swing_ankle: {kp: 6.677604660279679, kd: 0.416589158268631}
      hip_adduction: {kp: 15.573542088949642, kd: 1.0985247893536565}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1338110774336261, phi_a_st: 0.06013864438915375, dphi_b: -0.13767849569613663, dphi_k_st: 0.07732861000779054, dphi_k_sw: 0.09982908535431022, dphi_a_st: -0.09426927407772454, bias: -0.21839132503498535}
      inter_leg: {phi_t_st: 0.15216867672210732, phi_il: 0.08639887376231743, phi_k_st: 0.0288041172948758, phi_k_sw: -0.07909342856358247, phi_a_st: 0.023625174204826533, dphi_il: -0.2910655123134092, bias: 0.7333498613570598}
      stance_knee: {phi_k_st: -0.12898602655568597, dphi_k_st: 0.026762354477013865, bias: 0.12072808347964921}
      swing_knee: {phi_k_sw: 0.08563990885154331, dphi_k_sw: -0.040487869000769686, bias: -0.13417506937701326}
      stance_ankle: {phi_b: -0.03998073998639128, phi_k_st: -0.05717251741374797, phi_a_st: 0.15899606425139076, phi_a_sw: 0.12358375053401983, dphi_t_st: 0.02889148609455151, dphi_il: 0.07236243415691264, dphi_k_st: -0.15469585821715787, dphi_a_st: -0.010086568325556338, dphi_a_sw: 0.04075143796468482, bias: -0.4085684302285749}
      swing_ankle: {phi_a_sw: -0.05564091378612929, dphi_a_sw: 0.03849094320978651, bias: -0.03937571303958352}
      hip_adduction: {phi_a_st: 0.05791562314452282, dphi_a_st: 0.06585078509990296, phi_roll: -0.008191191246564481, phi_yaw: -0.09701614365428403, phi_add: 0.06097979567577353, dphi_roll: 0.29164435468741323, dphi_yaw: 0.06642829313437819, dphi_add: 0.04990807613890022, bias: 0.18453664071996245}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340565210486426, inter_leg: 1.1344952620021083, stance_knee: 1.0014754592300317, swing_knee: 1.0336697684128608, stance_ankle: 0.9524222824063124, swing_ankle: 0.9739229725243365, hip_adduction: 1.0279724124902243}
    pd_gains:
      upper_body: {kp: 36.86359732784807, kd: 1.1166983070198673}
      inter_leg: {kp: 28.097163757677553, kd: 0.22855966738876693}
      stance_knee: {kp: 39.607586161478274, kd: 1.2530805346897282}
      swing_knee: {kp: 2.7071974761906787, kd: 0.07748071497798201}
      stance_ankle: {kp: 34.42386199457235, kd: 0.4671775974673449}
      swing_ankle: {kp: 6.692894712764793, kd: 0.45597509984894224}
      hip_adduction: {kp: 15.577571641785875, kd: 1.1119996486221841}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13454518943057006, phi_a_st: 0.10120280053290986, dphi_b: -0.14381714494993017, dphi_k_st: 0.09253196856102927, dphi_k_sw: 0.09759423504516195, dphi_a_st: -0.09730844176172068, bias: -0.20696415540227875}
      inter_leg: {phi_t_st: 0.1445816848982167, phi_il: 0.07301269708111348, phi_k_st: 0.022322433923455887, phi_k_sw: -0.05295786023638658, phi_a_st: 0.02489210192541329, dphi_il: -0.25071325092019914, bias: 0.717814602088262}
      stance_knee: {phi_k_st: -0.14649520600783367, dphi_k_st: 0.002618102132035097, bias: 0.130830685842037}
      swing_knee: {phi_k_sw: 0.09089962659547365, dphi_k_sw: -0.013402337658472636, bias: -0.08733213998716217}
      stance_ankle: {phi_b: -0.014638106600392133, phi_k_st: -0.0884994222817567, phi_a_st: 0.15894454125484395, phi_a_sw: 0.13321427733965885, dphi_t_st: 0.008972314571369277, dphi_il: 0.08801322560192026, dphi_k_st: -0.17884724289516382, dphi_a_st: 0.0239024835873371, dphi_a_sw: 0.04953729687290056, bias: -0.3929529689797278}
      swing_ankle: {phi_a_sw: -0.04586378110820468, dphi_a_sw: 0.019637561849293755, bias: -0.0043823325882167315}
      hip_adduction: {phi_a_st: 0.06724233094136998, dphi_a_st: 0.05148786907798983, phi_roll: -0.032478177932921286, phi_yaw: -0.08790639712100241, phi_add: 0.08996855874721023, dphi_roll: 0.2803002325318969, dphi_yaw: 0.05960307559397986, dphi_add: 0.053443297144822204, bias: 0.18123728934104005}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.971633750090448, inter_leg: 1.1316906874725439, stance_knee: 0.9874313062358342, swing_knee: 1.0581577254859071, stance_ankle: 1.0113762050555268, swing_ankle: 0.9839473904559296, hip_adduction: 1.0149778234229434}
    pd_gains:
      upper_body: {kp: 36.83863415367975, kd: 1.0751099409813738}
      inter_leg: {kp: 28.07037651174868, kd: 0.2592043237761753}
      stance_knee: {kp: 39.613730329478464, kd: 1.2740458214374883}
      swing_knee: {kp: 2.6947863718726994, kd: 0.06824960433655482}
      stance_ankle: {kp: 34.431506451832625, kd: 0.46747287440706004}
      swing_ankle: {kp: 6.689691830095179, kd: 0.4184821783695893}
      hip_adduction: {kp: 15.594522894385104, kd: 1.1156506016385066}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13734657982878085, phi_a_st: 0.08759282552299558, dphi_b: -0.1462503336959169, dphi_k_st: 0.08274197103517467, dphi_k_sw: 0.10001250720500277, dphi_a_st: -0.08163828516930888, bias: -0.23547154989543803}
      inter_leg: {phi_t_st: 0.15092335142675603, phi_il: 0.08358595506146255, phi_k_st: 0.01925175478575488, phi_k_sw: -0.05585897075725921, phi_a_st: 0.015751891067181854, dphi_il: -0.264284605680992, bias: 0.6976367024168127}
      stance_knee: {phi_k_st: -0.1406535122928871, dphi_k_st: -0.005793459349512513, bias: 0.11878102319120827}
      swing_knee: {phi_k_sw: 0.10638566602118933, dphi_k_sw: -0.06019716217612085, bias: -0.08419517225600018}
      stance_ankle: {phi_b: 0.010625160009035208, phi_k_st: -0.06109672797652796, phi_a_st: 0.15591885372387498, phi_a_sw: 0.1341748470520579, dphi_t_st: 0.024763560191961225, dphi_il: 0.06281366651210865, dphi_k_st: -0.18010592349125196, dphi_a_st: 0.018170573116089626, dphi_a_sw: 0.04539641074165195, bias: -0.378919015765415}
      swing_ankle: {phi_a_sw: -0.07502453824336851, dphi_a_sw: 0.03802749146188302, bias: -0.031199521075489667}
      hip_adduction: {phi_a_st: 0.0724213713057189, dphi_a_st: 0.044971442086777884, phi_roll: -0.04889054363491299, phi_yaw: -0.07254483129500444, phi_add: 0.08726871748531355, dphi_roll: 0.27854126690888126, dphi_yaw: 0.05980372578965414, dphi_add: 0.05551662748482968, bias: 0.1758759167900626}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9169562255516919, inter_leg: 1.1396658794874217, stance_knee: 1.0294329477213309, swing_knee: 1.0506736742184741, stance_ankle: 1.0224934951833422, swing_ankle: 0.9850770924625627, hip_adduction: 1.0350805122555167}
    pd_gains:
      upper_body: {kp: 36.834597771343724, kd: 1.1061171038891713}
      inter_leg: {kp: 28.02617035572215, kd: 0.24418874341667546}
      stance_knee: {kp: 39.611608088421974, kd: 1.2752458775565214}
      swing_knee: {kp: 2.6975753173891595, kd: 0.0811560388140627}
      stance_ankle: {kp: 34.39632171515506, kd: 0.4445953553149939}
      swing_ankle: {kp: 6.685320831019329, kd: 0.42089946865293504}
      hip_adduction: {kp: 15.58219570382106, kd: 1.096142050557803}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1253714875578711, phi_a_st: 0.07242082683483146, dphi_b: -0.15204915742861833, dphi_k_st: 0.048153963061478455, dphi_k_sw: 0.10898489469342841, dphi_a_st: -0.09359789967363358, bias: -0.2388193260002645}
      inter_leg: {phi_t_st: 0.15068818929081937, phi_il: 0.06550711557528655, phi_k_st: 0.03126058411428807, phi_k_sw: -0.07847226389784508, phi_a_st: 0.008186733055067572, dphi_il: -0.22425091609966266, bias: 0.7279598789907296}
      stance_knee: {phi_k_st: -0.12871684433504865, dphi_k_st: 0.06718203784430365, bias: 0.12317544268076434}
      swing_knee: {phi_k_sw: 0.08868401096362448, dphi_k_sw: -0.019541838990900777, bias: -0.08512432049381223}
      stance_ankle: {phi_b: -0.0034352860355494072, phi_k_st: -0.0660121424959287, phi_a_st: 0.16091113848649227, phi_a_sw: 0.15021610095403798, dphi_t_st: 0.0295491101794024, dphi_il: 0.07178453024771973, dphi_k_st: -0.16270884320893783, dphi_a_st: -0.019345616839430594, dphi_a_sw: 0.037910359160513815, bias: -0.40409744792277036}
      swing_ankle: {phi_a_sw: -0.05328027124240129, dphi_a_sw: 0.022881514173711523, bias: -0.024484908997767778}
      hip_adduction: {phi_a_st: 0.07201100658117751, dphi_a_st: 0.059942847589655665, phi_roll: -0.01750156985841222, phi_yaw: -0.07352809173329466, phi_add: 0.07869618984216716, dphi_roll: 0.2876243898787693, dphi_yaw: 0.060725056540554614, dphi_add: 0.06327567597368507, bias: 0.16745733728800571}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.10825982964294, stance_knee: 0.9739956763819367, swing_knee: 1.0565814246332568, stance_ankle: 0.959149830025687, swing_ankle: 0.9812713865952244, hip_adduction: 0.9992692122869267}
    pd_gains:
      upper_body: {kp: 36.841518531607804, kd: 1.1029842332501039}
      inter_leg: {kp: 28.019618609488855, kd: 0.24845758395755532}
      stance_knee: {kp: 39.64027958021789, kd: 1.2683973470657715}
      swing_knee: {kp: 2.6846160095402083, kd: 0.062380404132956216}
      stance_ankle: {kp: 34.439470423245346, kd: 0.45039372397242855}
      swing_ankle: {kp: 6.685430950886054, kd: 0.44638761732301585}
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
      upper_body: {phi_b: 0.13078702906529563, phi_a_st: 0.056951942895572705, dphi_b: -0.12237988176625934, dphi_k_st: 0.10216455548261674, dphi_k_sw: 0.0902390451762791, dphi_a_st: -0.09308368224222399, bias: -0.229744686855381}
      inter_leg: {phi_t_st: 0.15160778226992982, phi_il: 0.06716718762344961, phi_k_st: 0.019441146222002003, phi_k_sw: -0.03634479859770484, phi_a_st: 0.02855894411537373, dphi_il: -0.24865646651106077, bias: 0.7397983625519096}
      stance_knee: {phi_k_st: -0.12003917755868251, dphi_k_st: 0.02737674783184181, bias: 0.12350354747638034}
      swing_knee: {phi_k_sw: 0.10588116697831973, dphi_k_sw: -0.08432728279941937, bias: -0.0709466986142563}
      stance_ankle: {phi_b: -0.025887138485323882, phi_k_st: -0.05980784125378026, phi_a_st: 0.19517424110431267, phi_a_sw: 0.13848321386473345, dphi_t_st: 0.037703703210430144, dphi_il: 0.0643595182910165, dphi_k_st: -0.1614803252315099, dphi_a_st: -0.0003077599416264295, dphi_a_sw: 0.03992489995598657, bias: -0.4073595032491413}
      swing_ankle: {phi_a_sw: -0.045566547913703424, dphi_a_sw: 0.028137581741512534, bias: -0.023805969761699255}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.12317417031877878, phi_roll: -0.01785185244871326, phi_yaw: -0.08936467069206375, phi_add: 0.06693244009904124, dphi_roll: 0.31973427819188655, dphi_yaw: 0.06906790600374636, dphi_add: 0.06944091857311312, bias: 0.1628971971268852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9467867075325201, inter_leg: 1.1556335037827188, stance_knee: 0.988637205472022, swing_knee: 1.057304338399205, stance_ankle: 0.9707715590388653, swing_ankle: 0.9806710070913536, hip_adduction: 1.0086211474803255}
    pd_gains:
      upper_body: {kp: 36.85990158209383, kd: 1.0925310023953367}
      inter_leg: {kp: 28.01544554397281, kd: 0.2458879573049743}
      stance_knee: {kp: 39.643273806042714, kd: 1.2675011168247508}
      swing_knee: {kp: 2.670886957524001, kd: 0.07019738768648143}
      stance_ankle: {kp: 34.42695911478518, kd: 0.4229218203492567}
      swing_ankle: {kp: 6.6872133846625355, kd: 0.44541931465562873}
      hip_adduction: {kp: 15.57882771994076, kd: 1.109450891715846}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.134164914831899, phi_a_st: 0.08629135193464871, dphi_b: -0.12612579002745053, dphi_k_st: 0.08706546059297725, dphi_k_sw: 0.10189431617213004, dphi_a_st: -0.09137853985250713, bias: -0.23015995401490535}
      inter_leg: {phi_t_st: 0.1502503066793452, phi_il: 0.05141425593437864, phi_k_st: 0.032818507898169334, phi_k_sw: -0.032880349226711555, phi_a_st: 0.038727446885306625, dphi_il: -0.2537816099313235, bias: 0.7277070613941209}
      stance_knee: {phi_k_st: -0.13494787363804986, dphi_k_st: 0.01982005409383939, bias: 0.14833277933829148}
      swing_knee: {phi_k_sw: 0.0819048543017251, dphi_k_sw: -0.007735331676389549, bias: -0.08184764579412737}
      stance_ankle: {phi_b: -0.020782916496373066, phi_k_st: -0.0610063055853628, phi_a_st: 0.14569453258739737, phi_a_sw: 0.12146911728477934, dphi_t_st: 0.042656080999507615, dphi_il: 0.059010635994394205, dphi_k_st: -0.1640355356675056, dphi_a_st: 0.008246743424732058, dphi_a_sw: 0.03942384353923169, bias: -0.3985750639784257}
      swing_ankle: {phi_a_sw: -0.06409278169198339, dphi_a_sw: 0.05927881383834013, bias: -0.019834206173439898}
      hip_adduction: {phi_a_st: 0.07905553102498765, dphi_a_st: 0.08022693096773952, phi_roll: -0.013246441926837162, phi_yaw: -0.08567748652844073, phi_add: 0.09599904335217752, dphi_roll: 0.261794626040618, dphi_yaw: 0.0758400678606393, dphi_add: 0.06263370126249436, bias: 0.14063841066656602}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9175928054969464, inter_leg: 1.1453798989276385, stance_knee: 1.0044794233602066, swing_knee: 1.047986392544162, stance_ankle: 1.0178543538810356, swing_ankle: 0.9982576266811045, hip_adduction: 1.0307516829626675}
    pd_gains:
      upper_body: {kp: 36.83340749598505, kd: 1.0660034296115353}
      inter_leg: {kp: 28.08749016556366, kd: 0.29706012914823166}
      stance_knee: {kp: 39.609414857481156, kd: 1.287283532347335}
      swing_knee: {kp: 2.715088792467231, kd: 0.08590069852342909}
      stance_ankle: {kp: 34.43592564732344, kd: 0.44215159978589097}
      swing_ankle: {kp: 6.692301979977705, kd: 0.4316377887276967}
      hip_adduction: {kp: 15.583080057451074, kd: 1.0946905739295687}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15148887611856812, phi_a_st: 0.07311403192566153, dphi_b: -0.12353805170961454, dphi_k_st: 0.052136835685804545, dphi_k_sw: 0.08103040296774962, dphi_a_st: -0.06851151590052892, bias: -0.21108253051525772}
      inter_leg: {phi_t_st: 0.13398662749561036, phi_il: 0.06430292678198743, phi_k_st: 0.01187256449023361, phi_k_sw: -0.05418846899237758, phi_a_st: 0.021256866217914994, dphi_il: -0.270901251907684, bias: 0.7246284161016486}
      stance_knee: {phi_k_st: -0.1388575443789974, dphi_k_st: 0.06646958471864851, bias: 0.11591659360308051}
      swing_knee: {phi_k_sw: 0.08699987897616314, dphi_k_sw: -0.022176522767484965, bias: -0.1157512699792219}
      stance_ankle: {phi_b: -0.015403320470156365, phi_k_st: -0.044590425499619994, phi_a_st: 0.16778634509082382, phi_a_sw: 0.14413931903336105, dphi_t_st: 0.029944507244447627, dphi_il: 0.0755227826588303, dphi_k_st: -0.16037120565133, dphi_a_st: 0.020348791528509293, dphi_a_sw: 0.03271594765995347, bias: -0.4026334391594008}
      swing_ankle: {phi_a_sw: -0.05070570002091372, dphi_a_sw: 0.01828838852174925, bias: 0.0012764496547652575}
      hip_adduction: {phi_a_st: 0.0702206529160628, dphi_a_st: 0.03969782727033369, phi_roll: -0.03510495914904409, phi_yaw: -0.08353676239672238, phi_add: 0.10160826850854413, dphi_roll: 0.2704152524111265, dphi_yaw: 0.04462497771624993, dphi_add: 0.06769458814742689, bias: 0.1574028372419227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9272817185920358, inter_leg: 1.1340597066507472, stance_knee: 0.998489587255539, swing_knee: 1.0444795319452826, stance_ankle: 0.9935968006736963, swing_ankle: 0.9922576249568182, hip_adduction: 1.0352955774369124}
    pd_gains:
      upper_body: {kp: 36.858221664808205, kd: 1.1010292257715144}
      inter_leg: {kp: 28.086326349235968, kd: 0.24468601938051274}
      stance_knee: {kp: 39.60409042270772, kd: 1.2985929729246677}
      swing_knee: {kp: 2.7194824151176924, kd: 0.0693027266152547}
      stance_ankle: {kp: 34.41422942851069, kd: 0.4658062700442206}
      swing_ankle: {kp: 6.689128604264994, kd: 0.43093333740914536}
      hip_adduction: {kp: 15.581858355939554, kd: 1.0518119971730577}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13085167009843868, phi_a_st: 0.06812391618621465, dphi_b: -0.1251573078981482, dphi_k_st: 0.06792031676547756, dphi_k_sw: 0.10245935735868289, dphi_a_st: -0.05915835828480316, bias: -0.2161395042243018}
      inter_leg: {phi_t_st: 0.13868553970226535, phi_il: 0.06576606038813858, phi_k_st: 0.002671991936202057, phi_k_sw: -0.05824641413621661, phi_a_st: 0.011703566489985459, dphi_il: -0.27014180181238506, bias: 0.7158382453308072}
      stance_knee: {phi_k_st: -0.13387662624881058, dphi_k_st: 0.06487921600794971, bias: 0.10773272289685856}
      swing_knee: {phi_k_sw: 0.10253143609451533, dphi_k_sw: -0.08179204098528245, bias: -0.08936239819066129}
      stance_ankle: {phi_b: -0.03021521101267821, phi_k_st: -0.04392942475686412, phi_a_st: 0.17416544020787753, phi_a_sw: 0.11812450020580609, dphi_t_st: 0.049014936781637305, dphi_il: 0.0659548877935016, dphi_k_st: -0.1660366384605591, dphi_a_st: -0.007096833524228498, dphi_a_sw: 0.032609294934327356, bias: -0.3949843910503058}
      swing_ankle: {phi_a_sw: -0.10632227559754422, dphi_a_sw: 0.07070118545643542, bias: 0.0012268314955494733}
      hip_adduction: {phi_a_st: 0.0774167977763655, dphi_a_st: 0.04676946692334758, phi_roll: -0.02987698285861788, phi_yaw: -0.09182075571342908, phi_add: 0.08103151162605599, dphi_roll: 0.31737553836875704, dphi_yaw: 0.07045511082941024, dphi_add: 0.0527954977172551, bias: 0.16390228474873406}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.933037492366239, inter_leg: 1.1445003750350613, stance_knee: 0.9739956763819367, swing_knee: 1.0270056235096272, stance_ankle: 0.9753640589298568, swing_ankle: 0.9497976399768392, hip_adduction: 0.9992692122869267}
    pd_gains:
      upper_body: {kp: 36.860340380103416, kd: 1.1110748763188558}
      inter_leg: {kp: 28.019618609488855, kd: 0.24845758395755532}
      stance_knee: {kp: 39.60726946005684, kd: 1.2913030160916787}
      swing_knee: {kp: 2.6846160095402083, kd: 0.062380404132956216}
      stance_ankle: {kp: 34.379039279685166, kd: 0.45574631842663715}
      swing_ankle: {kp: 6.663810841386694, kd: 0.44742050892188967}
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
      upper_body: {phi_b: 0.13078702906529563, phi_a_st: 0.056951942895572705, dphi_b: -0.11201616727273507, dphi_k_st: 0.07063198271454124, dphi_k_sw: 0.10581377019514022, dphi_a_st: -0.09982899520761361, bias: -0.229744686855381}
      inter_leg: {phi_t_st: 0.1521647219370129, phi_il: 0.05718578114509879, phi_k_st: 0.04121342769182732, phi_k_sw: -0.04726873757987096, phi_a_st: 0.02855894411537373, dphi_il: -0.2561704882130718, bias: 0.7143680078625007}
      stance_knee: {phi_k_st: -0.13766082072857921, dphi_k_st: 0.03113413467267397, bias: 0.1376973642149341}
      swing_knee: {phi_k_sw: 0.10332612386973755, dphi_k_sw: -0.015415739444947337, bias: -0.0747954638317522}
      stance_ankle: {phi_b: -0.027531534425909814, phi_k_st: -0.07380662482869149, phi_a_st: 0.16921906439057574, phi_a_sw: 0.1458940808521688, dphi_t_st: 0.019523446938128616, dphi_il: 0.08843035431092669, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.003915056534393368, dphi_a_sw: 0.03992489995598657, bias: -0.4050150408456563}
      swing_ankle: {phi_a_sw: -0.048639068796656824, dphi_a_sw: 0.028137581741512534, bias: -0.01809599353826867}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.05708587765897694, phi_roll: -0.01785185244871326, phi_yaw: -0.07169716942643281, phi_add: 0.06693244009904124, dphi_roll: 0.28118284001341737, dphi_yaw: 0.06687492106112479, dphi_add: 0.06147709543426458, bias: 0.1628971971268852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9215867566367961, inter_leg: 1.139432558742685, stance_knee: 1.0143129703127507, swing_knee: 1.041804084435569, stance_ankle: 1.0213398377100085, swing_ankle: 0.9729874121204132, hip_adduction: 1.0519321035514058}
    pd_gains:
      upper_body: {kp: 36.85881149024727, kd: 1.1029287537009766}
      inter_leg: {kp: 28.103930371032476, kd: 0.2611491377626698}
      stance_knee: {kp: 39.592522065416354, kd: 1.2561179660044821}
      swing_knee: {kp: 2.6704372503824585, kd: 0.07330683647203519}
      stance_ankle: {kp: 34.44960136301306, kd: 0.4237142441114479}
      swing_ankle: {kp: 6.695319731506774, kd: 0.4462395198768024}
      hip_adduction: {kp: 15.588839093185271, kd: 1.0604089542652628}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13430357551606897, phi_a_st: 0.08537302857975532, dphi_b: -0.1417697283396568, dphi_k_st: 0.06592837215983081, dphi_k_sw: 0.09566696009386147, dphi_a_st: -0.05274787262053132, bias: -0.24775115219181376}
      inter_leg: {phi_t_st: 0.12714650104943115, phi_il: 0.08703982853519522, phi_k_st: 0.004616675851219554, phi_k_sw: -0.08161450311964008, phi_a_st: 0.01609755130432083, dphi_il: -0.2335983860742397, bias: 0.7268168512303038}
      stance_knee: {phi_k_st: -0.13516752063914556, dphi_k_st: 0.07129578050351866, bias: 0.11279832888493503}
      swing_knee: {phi_k_sw: 0.09123343921046827, dphi_k_sw: -0.0567148745507524, bias: -0.12963712079204}
      stance_ankle: {phi_b: -0.00972263768906336, phi_k_st: -0.05870924295474071, phi_a_st: 0.17933465457620953, phi_a_sw: 0.16058990257930614, dphi_t_st: 0.034559535076978856, dphi_il: 0.05978928298632757, dphi_k_st: -0.1443647201441709, dphi_a_st: -0.008780310585356797, dphi_a_sw: 0.06854742208788933, bias: -0.4198802382249618}
      swing_ankle: {phi_a_sw: -0.04605105183995598, dphi_a_sw: 0.04305333422739648, bias: -0.02338398533094149}
      hip_adduction: {phi_a_st: 0.06285890498268673, dphi_a_st: 0.03859242090085488, phi_roll: -0.02637778287214981, phi_yaw: -0.08023786799557191, phi_add: 0.0955655456078654, dphi_roll: 0.2840952616197148, dphi_yaw: 0.05640798340147757, dphi_add: 0.06668069378812166, bias: 0.17400394885354178}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9025788296420011, inter_leg: 1.1490141885686858, stance_knee: 1.0322840750639695, swing_knee: 1.0607882720297135, stance_ankle: 0.9688880014991316, swing_ankle: 0.9772495500156513, hip_adduction: 1.0346485113992085}
    pd_gains:
      upper_body: {kp: 36.852214421746034, kd: 1.1030512670974681}
      inter_leg: {kp: 28.048122113410646, kd: 0.2651883790724909}
      stance_knee: {kp: 39.62879217358205, kd: 1.2744007925015102}
      swing_knee: {kp: 2.6790154726617206, kd: 0.07689142429857107}
      stance_ankle: {kp: 34.42998543482205, kd: 0.44432208926927574}
      swing_ankle: {kp: 6.675479092883084, kd: 0.4448317501412108}
      hip_adduction: {kp: 15.62242640879995, kd: 1.1003595111974331}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.11730219870598228, phi_a_st: 0.05825417430477603, dphi_b: -0.13872654182087657, dphi_k_st: 0.06813155737743094, dphi_k_sw: 0.111203317800195, dphi_a_st: -0.06779157742579146, bias: -0.24553141337722975}
      inter_leg: {phi_t_st: 0.14388939446926152, phi_il: 0.05335987281522141, phi_k_st: 0.02595380580782011, phi_k_sw: -0.07166256714568926, phi_a_st: 0.019327759177180784, dphi_il: -0.2471451409342069, bias: 0.7269661316538104}
      stance_knee: {phi_k_st: -0.13308727368005044, dphi_k_st: 0.028793576558989696, bias: 0.13054627812191852}
      swing_knee: {phi_k_sw: 0.09741424768506407, dphi_k_sw: -0.08081812221242472, bias: -0.12746109846273998}
      stance_ankle: {phi_b: -0.007571918304195313, phi_k_st: -0.07715485004566876, phi_a_st: 0.17023731563394978, phi_a_sw: 0.13094620754918945, dphi_t_st: 0.02156889514713374, dphi_il: 0.0768654402281162, dphi_k_st: -0.17342160970290324, dphi_a_st: 0.014207649787914434, dphi_a_sw: 0.04214401816141785, bias: -0.4142410102963374}
      swing_ankle: {phi_a_sw: -0.11050690135974633, dphi_a_sw: 0.01813372550855794, bias: -0.019484102687666635}
      hip_adduction: {phi_a_st: 0.05274134615725779, dphi_a_st: 0.043218155539989075, phi_roll: -0.01971660155997857, phi_yaw: -0.08784084603058942, phi_add: 0.08953953105257476, dphi_roll: 0.3000534127490921, dphi_yaw: 0.04672441209594667, dphi_add: 0.04516598629880266, bias: 0.16476756864306114}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9635303133338793, inter_leg: 1.1449168183712364, stance_knee: 1.0041271157084477, swing_knee: 1.071070845816237, stance_ankle: 0.9724528170038034, swing_ankle: 0.973337894046803, hip_adduction: 0.9993434779038173}
    pd_gains:
      upper_body: {kp: 36.8432737604827, kd: 1.1033311582442875}
      inter_leg: {kp: 28.08947621364411, kd: 0.30416092351173296}
      stance_knee: {kp: 39.65731452232361, kd: 1.2790977927326812}
      swing_knee: {kp: 2.7102837747291657, kd: 0.08316713114874394}
      stance_ankle: {kp: 34.44266132621791, kd: 0.4391920908506233}
      swing_ankle: {kp: 6.7029725638785695, kd: 0.41098996812129507}
      hip_adduction: {kp: 15.560227724828597, kd: 1.0543290332703557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1473320426139865, phi_a_st: 0.09779555794918048, dphi_b: -0.14924743158979742, dphi_k_st: 0.07471794600903095, dphi_k_sw: 0.09054669512217506, dphi_a_st: -0.06034720465924466, bias: -0.24272645219717848}
      inter_leg: {phi_t_st: 0.1407673376604579, phi_il: 0.09331409789521133, phi_k_st: 0.024929918075852587, phi_k_sw: -0.07502027627164895, phi_a_st: 0.02130103312884151, dphi_il: -0.2720243996816566, bias: 0.7358051475280898}
      stance_knee: {phi_k_st: -0.12834361020258223, dphi_k_st: 0.0322779253145804, bias: 0.10172030444173473}
      swing_knee: {phi_k_sw: 0.09225753994068328, dphi_k_sw: -0.05601203559996345, bias: -0.10954099935290139}
      stance_ankle: {phi_b: -0.011820686983379977, phi_k_st: -0.060375415533630725, phi_a_st: 0.18327106933368215, phi_a_sw: 0.13965524158658105, dphi_t_st: 0.03486522830734945, dphi_il: 0.07602760715513886, dphi_k_st: -0.15836475614818546, dphi_a_st: -0.0216229228788841, dphi_a_sw: 0.031369084808714996, bias: -0.40788270130881615}
      swing_ankle: {phi_a_sw: -0.03731183067057169, dphi_a_sw: 0.022929186950276913, bias: -0.007905830501629272}
      hip_adduction: {phi_a_st: 0.06940740170628139, dphi_a_st: 0.04545263516184964, phi_roll: -0.01874716179100261, phi_yaw: -0.08151606759236363, phi_add: 0.09609405771676854, dphi_roll: 0.26245828957112427, dphi_yaw: 0.047400883903004405, dphi_add: 0.04400336152045741, bias: 0.18076840227384253}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.938526943778513, inter_leg: 1.1301492776410382, stance_knee: 1.007564949662018, swing_knee: 1.0316397738730674, stance_ankle: 1.0261836432513658, swing_ankle: 0.9840105665725075, hip_adduction: 1.0414525500591505}
    pd_gains:
      upper_body: {kp: 36.85719512119894, kd: 1.0913476543658664}
      inter_leg: {kp: 28.06093596148392, kd: 0.26104553604243314}
      stance_knee: {kp: 39.597789636894774, kd: 1.2766205972510316}
      swing_knee: {kp: 2.688718511023718, kd: 0.08670379903665744}
      stance_ankle: {kp: 34.392702842933, kd: 0.4522916689258396}
      swing_ankle: {kp: 6.68465285963137, kd: 0.45322953620300055}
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
      upper_body: {phi_b: 0.13007410345995998, phi_a_st: 0.06915260375262357, dphi_b: -0.13700684910263505, dphi_k_st: 0.05931443537916979, dphi_k_sw: 0.10932106076365715, dphi_a_st: -0.09085532701473521, bias: -0.2187341412205123}
      inter_leg: {phi_t_st: 0.1433337094964055, phi_il: 0.06754286925636718, phi_k_st: 0.015407272557424537, phi_k_sw: -0.058381879600240834, phi_a_st: 0.013287746544471127, dphi_il: -0.24472192810404794, bias: 0.7214725351174748}
      stance_knee: {phi_k_st: -0.1379363170983893, dphi_k_st: 0.03052812590316044, bias: 0.12194207070029679}
      swing_knee: {phi_k_sw: 0.08937361266724309, dphi_k_sw: -0.07975067529604266, bias: -0.12432007714841423}
      stance_ankle: {phi_b: -0.029362464378239042, phi_k_st: -0.048363750883005145, phi_a_st: 0.16658976354741514, phi_a_sw: 0.14296534834047908, dphi_t_st: 0.026354658436510508, dphi_il: 0.08145107447165312, dphi_k_st: -0.1932487174058659, dphi_a_st: -0.006723287920641128, dphi_a_sw: 0.06592462577902769, bias: -0.3976356063685106}
      swing_ankle: {phi_a_sw: -0.04492005467434904, dphi_a_sw: 0.027427808378096746, bias: -0.02611231134123857}
      hip_adduction: {phi_a_st: 0.08281149398481084, dphi_a_st: 0.058301838573659184, phi_roll: -0.03502042875596479, phi_yaw: -0.09290209475483341, phi_add: 0.058424085514708964, dphi_roll: 0.29859106363624055, dphi_yaw: 0.05809604558020324, dphi_add: 0.059107718958091374, bias: 0.15353447805366874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9714482325799301, inter_leg: 1.1317142030180183, stance_knee: 0.9862907535693184, swing_knee: 1.058282158621525, stance_ankle: 1.0021826064544856, swing_ankle: 0.9823281433366443, hip_adduction: 1.00476351837285}
    pd_gains:
      upper_body: {kp: 36.846797710970925, kd: 1.0857232707590356}
      inter_leg: {kp: 28.081405067609428, kd: 0.2481987187772688}
      stance_knee: {kp: 39.59615660556768, kd: 1.270696150001052}
      swing_knee: {kp: 2.697490130071831, kd: 0.07404221939794346}
      stance_ankle: {kp: 34.425447799839816, kd: 0.47336254040022624}
      swing_ankle: {kp: 6.687178139083468, kd: 0.42363994883212874}
      hip_adduction: {kp: 15.560607772635581, kd: 1.120185897291799}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12559208988237058, phi_a_st: 0.08695393217156228, dphi_b: -0.11763328588234365, dphi_k_st: 0.09418534521341652, dphi_k_sw: 0.09845032488464356, dphi_a_st: -0.058493622333338546, bias: -0.21043821013503666}
      inter_leg: {phi_t_st: 0.13699236214877053, phi_il: 0.08455071442638668, phi_k_st: 0.014268081712587337, phi_k_sw: -0.04232225884030712, phi_a_st: 0.02580685971459561, dphi_il: -0.2506751683103653, bias: 0.6991389511514504}
      stance_knee: {phi_k_st: -0.13895800890467416, dphi_k_st: 0.01273253396763218, bias: 0.11851836413271626}
      swing_knee: {phi_k_sw: 0.10648572359227242, dphi_k_sw: -0.05610661456557028, bias: -0.08584023606149313}
      stance_ankle: {phi_b: 0.012506063014083975, phi_k_st: -0.04135536399351524, phi_a_st: 0.15062376353976226, phi_a_sw: 0.14170065224414932, dphi_t_st: 0.05333132087155512, dphi_il: 0.06894884253190495, dphi_k_st: -0.15917398801551702, dphi_a_st: -0.016639806142385697, dphi_a_sw: 0.058604365474497586, bias: -0.4219002242173217}
      swing_ankle: {phi_a_sw: -0.08408734080290187, dphi_a_sw: 0.028230590060589356, bias: -0.0020653222331858644}
      hip_adduction: {phi_a_st: 0.07110367591931104, dphi_a_st: 0.05586738580779336, phi_roll: -0.0006976409619911101, phi_yaw: -0.08302249558224807, phi_add: 0.09304473449374046, dphi_roll: 0.292811998043002, dphi_yaw: 0.06676268444998892, dphi_add: 0.03239139516995851, bias: 0.18327141973117017}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9341990277829135, inter_leg: 1.1219028385002492, stance_knee: 0.9867408058070424, swing_knee: 1.0273508479557478, stance_ankle: 0.993621477772216, swing_ankle: 0.9884131251681496, hip_adduction: 1.0003437300152203}
    pd_gains:
      upper_body: {kp: 36.85400758825795, kd: 1.0882687870627625}
      inter_leg: {kp: 28.076262213983494, kd: 0.24930382530030176}
      stance_knee: {kp: 39.600168737779825, kd: 1.2774014205551958}
      swing_knee: {kp: 2.6832439977786215, kd: 0.06729159726275663}
      stance_ankle: {kp: 34.424583413543246, kd: 0.44731094959568074}
      swing_ankle: {kp: 6.690492420652642, kd: 0.43764236176925136}
      hip_adduction: {kp: 15.568700340587247, kd: 1.083616517645761}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1384282069756947, phi_a_st: 0.08627910482432384, dphi_b: -0.12631844535192502, dphi_k_st: 0.06708560616295633, dphi_k_sw: 0.10233488702019629, dphi_a_st: -0.07017381350322165, bias: -0.21903492084512413}
      inter_leg: {phi_t_st: 0.13988521551648397, phi_il: 0.06133140486708587, phi_k_st: 0.0027872395720987863, phi_k_sw: -0.07259926548670487, phi_a_st: 0.01778258216191834, dphi_il: -0.2638814736477811, bias: 0.7294993681485591}
      stance_knee: {phi_k_st: -0.11916197830699021, dphi_k_st: 0.07013918906615106, bias: 0.11480118350464033}
      swing_knee: {phi_k_sw: 0.08924892058112077, dphi_k_sw: -0.06443906703601628, bias: -0.08834983776730271}
      stance_ankle: {phi_b: -0.009284804839920118, phi_k_st: -0.03626555307868984, phi_a_st: 0.140314447162761, phi_a_sw: 0.11961534790867892, dphi_t_st: 0.05241178793955947, dphi_il: 0.06647639456960773, dphi_k_st: -0.16067815758078505, dphi_a_st: -0.0265584406867552, dphi_a_sw: 0.04969091004393946, bias: -0.40568109757788234}
      swing_ankle: {phi_a_sw: -0.08627187623165827, dphi_a_sw: 0.06121872331354303, bias: -0.017563607034214244}
      hip_adduction: {phi_a_st: 0.06680995563226903, dphi_a_st: 0.04603422027634018, phi_roll: -0.005025528998316205, phi_yaw: -0.08517776586753487, phi_add: 0.11622947465563745, dphi_roll: 0.3024165066571654, dphi_yaw: 0.06797969999608143, dphi_add: 0.058581463939846, bias: 0.17555314686966692}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9324054472670174, inter_leg: 1.1456710887213166, stance_knee: 1.0095859800859215, swing_knee: 1.028884179875416, stance_ankle: 0.9859862000260864, swing_ankle: 0.9796774034461099, hip_adduction: 0.994468302134881}
    pd_gains:
      upper_body: {kp: 36.86517895075224, kd: 1.0970268326322803}
      inter_leg: {kp: 28.09942975167216, kd: 0.22785936023121492}
      stance_knee: {kp: 39.6072842084782, kd: 1.285574972136689}
      swing_knee: {kp: 2.6802033207660516, kd: 0.08786264517865477}
      stance_ankle: {kp: 34.42783710051171, kd: 0.4208237778608157}
      swing_ankle: {kp: 6.69127377911227, kd: 0.44748573834371397}
      hip_adduction: {kp: 15.568853456675656, kd: 1.1032997413016539}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13575974884497508, phi_a_st: 0.07934558471620093, dphi_b: -0.1280307783439131, dphi_k_st: 0.07324956356093616, dphi_k_sw: 0.09326986850369265, dphi_a_st: -0.07862807490388866, bias: -0.2029068243915757}
      inter_leg: {phi_t_st: 0.14677664443862296, phi_il: 0.06297028876084917, phi_k_st: 0.04584813618215105, phi_k_sw: -0.04577663953908913, phi_a_st: 0.03687690902926637, dphi_il: -0.25200946760430054, bias: 0.7038401061463152}
      stance_knee: {phi_k_st: -0.13817829757010128, dphi_k_st: 0.02870681786164328, bias: 0.138221676999739}
      swing_knee: {phi_k_sw: 0.08855446887641519, dphi_k_sw: -0.012359966406562223, bias: -0.0820117092943762}
      stance_ankle: {phi_b: -0.007045381899279113, phi_k_st: -0.06962153126718644, phi_a_st: 0.18629459776912854, phi_a_sw: 0.158897288763244, dphi_t_st: 0.03773539476009212, dphi_il: 0.05680331807508297, dphi_k_st: -0.19567598506416892, dphi_a_st: -0.006745849447684939, dphi_a_sw: 0.04403674030035578, bias: -0.39245193359709035}
      swing_ankle: {phi_a_sw: -0.05094440057683023, dphi_a_sw: 0.04865785653570304, bias: -0.03674862793906974}
      hip_adduction: {phi_a_st: 0.07163382433530878, dphi_a_st: 0.04201480205418127, phi_roll: -0.02651775976391634, phi_yaw: -0.08727746488750898, phi_add: 0.0686288216150842, dphi_roll: 0.2640803001043383, dphi_yaw: 0.08652220478507505, dphi_add: 0.05803600491742734, bias: 0.13369638576511478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9360026207328578, inter_leg: 1.1514647663785322, stance_knee: 0.9994688872223605, swing_knee: 1.0277079872093415, stance_ankle: 0.9827021517271993, swing_ankle: 0.9863734075863684, hip_adduction: 1.0642119973417286}
    pd_gains:
      upper_body: {kp: 36.85835677420347, kd: 1.0885216260855468}
      inter_leg: {kp: 28.0681803753071, kd: 0.23505091948119516}
      stance_knee: {kp: 39.597457341539, kd: 1.2656111409248822}
      swing_knee: {kp: 2.6701629848638118, kd: 0.08601944478201602}
      stance_ankle: {kp: 34.39887578503815, kd: 0.41655962410092545}
      swing_ankle: {kp: 6.679788447269574, kd: 0.45627046732717325}
      hip_adduction: {kp: 15.586061772015494, kd: 1.0738315890078216}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13163293699199854, phi_a_st: 0.06519346830029486, dphi_b: -0.14198238562027465, dphi_k_st: 0.05227148494409326, dphi_k_sw: 0.10694002304834008, dphi_a_st: -0.08782556403939716, bias: -0.21102867533930345}
      inter_leg: {phi_t_st: 0.15725405840754442, phi_il: 0.07394647866852519, phi_k_st: 0.016328456283093387, phi_k_sw: -0.07305273307522077, phi_a_st: 0.030603678340544876, dphi_il: -0.2815395208590458, bias: 0.711459389086372}
      stance_knee: {phi_k_st: -0.14896920865929494, dphi_k_st: 0.02657947854822224, bias: 0.10601863074615482}
      swing_knee: {phi_k_sw: 0.09076095925762329, dphi_k_sw: -0.04551524662259545, bias: -0.12617913160175923}
      stance_ankle: {phi_b: -0.034506604815905235, phi_k_st: -0.08892831865270194, phi_a_st: 0.17011184296779955, phi_a_sw: 0.14314040930295754, dphi_t_st: 0.027737668771209503, dphi_il: 0.09071075033040242, dphi_k_st: -0.19287591307163277, dphi_a_st: -0.010166745220979847, dphi_a_sw: 0.05430787648113573, bias: -0.4213852259126681}
      swing_ankle: {phi_a_sw: -0.041553062523554125, dphi_a_sw: 0.03921021547177342, bias: -0.027396301155809908}
      hip_adduction: {phi_a_st: 0.07189223392642113, dphi_a_st: 0.05642688345997158, phi_roll: -0.01157842034103338, phi_yaw: -0.09715251483444114, phi_add: 0.06023465474614246, dphi_roll: 0.3180355382902296, dphi_yaw: 0.06449314936105029, dphi_add: 0.05212850373663492, bias: 0.15236129295519868}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9637240028683913, inter_leg: 1.1287417158013666, stance_knee: 0.9955299239741203, swing_knee: 1.0576990507123514, stance_ankle: 0.9608332074709137, swing_ankle: 0.9649456163647002, hip_adduction: 1.0007914525116786}
    pd_gains:
      upper_body: {kp: 36.828875900142044, kd: 1.0876490645157806}
      inter_leg: {kp: 28.076020527782635, kd: 0.25806038231839795}
      stance_knee: {kp: 39.587603459540084, kd: 1.26811126154428}
      swing_knee: {kp: 2.7039041071734466, kd: 0.07285885745834453}
      stance_ankle: {kp: 34.396626158553296, kd: 0.4213507082276258}
      swing_ankle: {kp: 6.6832809834959805, kd: 0.43090690018571187}
      hip_adduction: {kp: 15.549769793261056, kd: 1.0743392890260388}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13686130744912026, phi_a_st: 0.08493307436272547, dphi_b: -0.14599132884839086, dphi_k_st: 0.06829275692303918, dphi_k_sw: 0.10634351946039719, dphi_a_st: -0.060397006203267004, bias: -0.21872424681635305}
      inter_leg: {phi_t_st: 0.13951892989159148, phi_il: 0.08135093050653358, phi_k_st: 0.007477933643270303, phi_k_sw: -0.0746526109221752, phi_a_st: 0.014325067013481048, dphi_il: -0.24969960704745947, bias: 0.7197619055537741}
      stance_knee: {phi_k_st: -0.10706351604009076, dphi_k_st: 0.07070818422799205, bias: 0.09821505902647995}
      swing_knee: {phi_k_sw: 0.0861300333450385, dphi_k_sw: -0.05643829931929597, bias: -0.10124399594306353}
      stance_ankle: {phi_b: -0.03259416955672813, phi_k_st: -0.04880111939373242, phi_a_st: 0.1754366339737617, phi_a_sw: 0.13565615785910423, dphi_t_st: 0.06278912186038399, dphi_il: 0.06923656852319571, dphi_k_st: -0.14841056484825954, dphi_a_st: -0.018903024402642687, dphi_a_sw: 0.0307867820051181, bias: -0.41937533468453336}
      swing_ankle: {phi_a_sw: -0.04273195833000946, dphi_a_sw: 0.03285010895819692, bias: -0.017415489751873712}
      hip_adduction: {phi_a_st: 0.058099606886652756, dphi_a_st: 0.029969037325049654, phi_roll: -0.016924187618405334, phi_yaw: -0.08665904560442497, phi_add: 0.12111585228504479, dphi_roll: 0.29642395962138746, dphi_yaw: 0.06454334268133567, dphi_add: 0.06909735534312189, bias: 0.17914125642473686}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9082405095404334, inter_leg: 1.1158498515108397, stance_knee: 1.0305212461699873, swing_knee: 1.039053016215509, stance_ankle: 1.019362211955825, swing_ankle: 0.994169144013612, hip_adduction: 1.0429011034450828}
    pd_gains:
      upper_body: {kp: 36.85086435606121, kd: 1.1049953276904227}
      inter_leg: {kp: 28.065941168592463, kd: 0.28035634046265984}
      stance_knee: {kp: 39.61072336644635, kd: 1.2658269844789118}
      swing_knee: {kp: 2.6865970632708707, kd: 0.08501199527858398}
      stance_ankle: {kp: 34.44186509119418, kd: 0.4533882690826577}
      swing_ankle: {kp: 6.699258706841318, kd: 0.43484061917652717}
      hip_adduction: {kp: 15.585685823373717, kd: 1.1149756404835243}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12960117125215007, phi_a_st: 0.06772944870075517, dphi_b: -0.12018045491608062, dphi_k_st: 0.05180476945420102, dphi_k_sw: 0.10313192640814724, dphi_a_st: -0.065345756985562, bias: -0.21825182236222193}
      inter_leg: {phi_t_st: 0.13291723172872294, phi_il: 0.044006881523479396, phi_k_st: -0.0012656819522722535, phi_k_sw: -0.05877410734343369, phi_a_st: 0.005737403472572999, dphi_il: -0.22701755158329617, bias: 0.738832290412186}
      stance_knee: {phi_k_st: -0.13854300778993378, dphi_k_st: 0.07561754261267328, bias: 0.10650141619008961}
      swing_knee: {phi_k_sw: 0.08871571479288962, dphi_k_sw: -0.07157220463864111, bias: -0.13434053137437346}
      stance_ankle: {phi_b: -0.007347905529031046, phi_k_st: -0.06254468604422866, phi_a_st: 0.1818718711661223, phi_a_sw: 0.14809805850383176, dphi_t_st: 0.03602507419835625, dphi_il: 0.07229151986977282, dphi_k_st: -0.16603462707719474, dphi_a_st: -0.01045237335351001, dphi_a_sw: 0.05280434450204601, bias: -0.4093447545069758}
      swing_ankle: {phi_a_sw: -0.055298955835744464, dphi_a_sw: 0.026807140396097114, bias: -0.025578275688972064}
      hip_adduction: {phi_a_st: 0.07369755441006978, dphi_a_st: 0.05672440430512576, phi_roll: -0.034280982251070784, phi_yaw: -0.09725219841473438, phi_add: 0.030277717161632765, dphi_roll: 0.3063591518588589, dphi_yaw: 0.0509841150626586, dphi_add: 0.06759975278080015, bias: 0.16414719096279082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9296412489752438, inter_leg: 1.140899472722509, stance_knee: 0.9662138989760095, swing_knee: 1.0491835537440817, stance_ankle: 1.0141374002945216, swing_ankle: 0.9768390015874884, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.85683622193666, kd: 1.100297097946592}
      inter_leg: {kp: 28.020161849996114, kd: 0.25815330188347846}
      stance_knee: {kp: 39.59769774087945, kd: 1.294645473610234}
      swing_knee: {kp: 2.685152046013374, kd: 0.07326378908375955}
      stance_ankle: {kp: 34.394100581100325, kd: 0.4504731366724162}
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
      upper_body: {phi_b: 0.1354008965775031, phi_a_st: 0.07560079685786386, dphi_b: -0.1261727663604148, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.09571681518340233, dphi_a_st: -0.09702548184006551, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.1489921110222344, phi_il: 0.053043672713408645, phi_k_st: 0.005869784795213125, phi_k_sw: -0.04725597427236128, phi_a_st: 0.026869851948956438, dphi_il: -0.24445651937190857, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.10718431757595312, dphi_k_st: 0.02501644475169897, bias: 0.10890280745332592}
      swing_knee: {phi_k_sw: 0.09270779473342429, dphi_k_sw: -0.018731135258876774, bias: -0.12791810526081981}
      stance_ankle: {phi_b: -0.013186567075395858, phi_k_st: -0.05898895628318631, phi_a_st: 0.14430985097356533, phi_a_sw: 0.11717341393048576, dphi_t_st: 0.04571601467914981, dphi_il: 0.0643709635883626, dphi_k_st: -0.16010433130884122, dphi_a_st: 0.012593648276732343, dphi_a_sw: 0.043850211501241444, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.05422461197832516, dphi_a_sw: 0.07064788693433018, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.0707295906544861, dphi_a_st: 0.055663798871901926, phi_roll: -0.007213856787375502, phi_yaw: -0.07180293662422144, phi_add: 0.04921152432930201, dphi_roll: 0.2728570519121487, dphi_yaw: 0.06956104805162046, dphi_add: 0.06204232845497574, bias: 0.17026617732349478}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9514209544245671, inter_leg: 1.1007029831020154, stance_knee: 0.9963721853750843, swing_knee: 1.0637361419378595, stance_ankle: 0.9973716976021789, swing_ankle: 0.9865600542644621, hip_adduction: 1.0079163552248214}
    pd_gains:
      upper_body: {kp: 36.839386368550265, kd: 1.0881219623089031}
      inter_leg: {kp: 28.07129324144138, kd: 0.2500221870331355}
      stance_knee: {kp: 39.63705579501812, kd: 1.2820920445931436}
      swing_knee: {kp: 2.687787016185195, kd: 0.07141364637676433}
      stance_ankle: {kp: 34.39560604853235, kd: 0.46485506012377553}
      swing_ankle: {kp: 6.679181677256416, kd: 0.4161501665642502}
      hip_adduction: {kp: 15.55814419452415, kd: 1.1110213922262118}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15595385302903922, phi_a_st: 0.08937436973703512, dphi_b: -0.1342366719956716, dphi_k_st: 0.06733098521507962, dphi_k_sw: 0.1073238532853929, dphi_a_st: -0.09485748715054802, bias: -0.2203044018549819}
      inter_leg: {phi_t_st: 0.16976796183678272, phi_il: 0.04987756185758176, phi_k_st: 0.02803858806071895, phi_k_sw: -0.05881779048767561, phi_a_st: 0.027285269082615346, dphi_il: -0.2449662692259595, bias: 0.7296187349650164}
      stance_knee: {phi_k_st: -0.1279428825493364, dphi_k_st: 0.07464775173938909, bias: 0.13078732233421228}
      swing_knee: {phi_k_sw: 0.09182839283244959, dphi_k_sw: -0.004692016386612921, bias: -0.09681223071856358}
      stance_ankle: {phi_b: -0.021352285311556987, phi_k_st: -0.06414526418508629, phi_a_st: 0.16700609550590817, phi_a_sw: 0.1263784413893696, dphi_t_st: 0.018250560179210847, dphi_il: 0.04929028918885059, dphi_k_st: -0.17859476194906443, dphi_a_st: -0.003165055041019985, dphi_a_sw: 0.04254700725090815, bias: -0.4036845540336975}
      swing_ankle: {phi_a_sw: -0.05972084053481342, dphi_a_sw: 0.02038105964953419, bias: -0.05393880476315039}
      hip_adduction: {phi_a_st: 0.08380844785082445, dphi_a_st: 0.06273830366150505, phi_roll: 0.0023974668227889485, phi_yaw: -0.08424776076929737, phi_add: 0.10496000081260654, dphi_roll: 0.3108527991124869, dphi_yaw: 0.07128368434092448, dphi_add: 0.049300094883931125, bias: 0.16155092857469686}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9527466233719973, inter_leg: 1.1164126323130192, stance_knee: 0.9800124531415046, swing_knee: 1.04951079667167, stance_ankle: 1.0058132906396522, swing_ankle: 0.9718166254381765, hip_adduction: 1.0164751978903985}
    pd_gains:
      upper_body: {kp: 36.83669809362597, kd: 1.0798360152949036}
      inter_leg: {kp: 28.086408004408373, kd: 0.24579956172320347}
      stance_knee: {kp: 39.61944453842681, kd: 1.3064191862227585}
      swing_knee: {kp: 2.6899252691241724, kd: 0.08001155204396614}
      stance_ankle: {kp: 34.44250932710603, kd: 0.4548610503572157}
      swing_ankle: {kp: 6.6804785572490974, kd: 0.44799448278353704}
      hip_adduction: {kp: 15.550688716288846, kd: 1.1065255919392245}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14938173702403712, phi_a_st: 0.08817925529685956, dphi_b: -0.1555546812271305, dphi_k_st: 0.07067325920294901, dphi_k_sw: 0.10969210052011735, dphi_a_st: -0.09241131977343477, bias: -0.24303810863437808}
      inter_leg: {phi_t_st: 0.1500366682795456, phi_il: 0.05752482099831794, phi_k_st: 0.00375730704778963, phi_k_sw: -0.061901600866166674, phi_a_st: -0.0006413384446115767, dphi_il: -0.2433813485487677, bias: 0.7268712569780049}
      stance_knee: {phi_k_st: -0.12444014540103167, dphi_k_st: 0.06615431247648831, bias: 0.11708576369787069}
      swing_knee: {phi_k_sw: 0.10129107253486493, dphi_k_sw: -0.06921115878759, bias: -0.09539255146252124}
      stance_ankle: {phi_b: -0.02076846872375001, phi_k_st: -0.06137052404006175, phi_a_st: 0.19479853640966574, phi_a_sw: 0.12456360030371363, dphi_t_st: 0.056787694757082244, dphi_il: 0.0477131640965337, dphi_k_st: -0.15719950534253632, dphi_a_st: -0.0028389402957145087, dphi_a_sw: 0.05308159660270272, bias: -0.4029332809073649}
      swing_ankle: {phi_a_sw: -0.045909913622265146, dphi_a_sw: 0.05764080853889166, bias: -0.027578307520000594}
      hip_adduction: {phi_a_st: 0.056394284801059395, dphi_a_st: 0.13325613353238996, phi_roll: 0.0013107818537533029, phi_yaw: -0.0906602623110766, phi_add: 0.11201664075321317, dphi_roll: 0.3055591446560426, dphi_yaw: 0.07058205507575355, dphi_add: 0.06395806384170892, bias: 0.17087290027350371}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9297964954133047, inter_leg: 1.1370989824750082, stance_knee: 1.0086322677530748, swing_knee: 1.0458294057975943, stance_ankle: 1.0066680398525532, swing_ankle: 0.9500780019339827, hip_adduction: 0.9992415793311242}
    pd_gains:
      upper_body: {kp: 36.84085815783777, kd: 1.0985012633220839}
      inter_leg: {kp: 28.018032051163562, kd: 0.2518204994068529}
      stance_knee: {kp: 39.617279992911655, kd: 1.2661835336230003}
      swing_knee: {kp: 2.6953568848274667, kd: 0.0669756646363175}
      stance_ankle: {kp: 34.44213217214568, kd: 0.4516768305345885}
      swing_ankle: {kp: 6.653028223173088, kd: 0.42272027403500534}
      hip_adduction: {kp: 15.62415430503917, kd: 1.1033243601080591}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12703215973330514, phi_a_st: 0.06603877985472237, dphi_b: -0.14626252515544796, dphi_k_st: 0.050721310790805205, dphi_k_sw: 0.09444965649257162, dphi_a_st: -0.10754804952272343, bias: -0.2284775839497092}
      inter_leg: {phi_t_st: 0.15172843987709134, phi_il: 0.06283278971927109, phi_k_st: 0.02889215332695449, phi_k_sw: -0.041235396798566935, phi_a_st: 0.031476965433156916, dphi_il: -0.2560049046621758, bias: 0.7094557602317405}
      stance_knee: {phi_k_st: -0.13838320735812387, dphi_k_st: 0.027634291199047135, bias: 0.12629157893451973}
      swing_knee: {phi_k_sw: 0.08772548825114826, dphi_k_sw: -0.020072420577315016, bias: -0.08551137209925014}
      stance_ankle: {phi_b: -0.013057019707501907, phi_k_st: -0.059035889769716285, phi_a_st: 0.17607880148200564, phi_a_sw: 0.1487013295011617, dphi_t_st: 0.044889310152522954, dphi_il: 0.06619830506618686, dphi_k_st: -0.1523532023911029, dphi_a_st: -0.0036330243046604205, dphi_a_sw: 0.033548939132722, bias: -0.4039429196334019}
      swing_ankle: {phi_a_sw: -0.04448208296128968, dphi_a_sw: 0.02532708534321085, bias: -0.03125520925097064}
      hip_adduction: {phi_a_st: 0.08185684384775202, dphi_a_st: 0.05763504891206169, phi_roll: -0.004215911330386837, phi_yaw: -0.07293602986809919, phi_add: 0.057515711278932465, dphi_roll: 0.2848233063568238, dphi_yaw: 0.06284366736092126, dphi_add: 0.0641374173280161, bias: 0.17050475518880445}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388505473339736, inter_leg: 1.1453923966850483, stance_knee: 1.0034535092968888, swing_knee: 1.0567506842581817, stance_ankle: 1.0083436066646687, swing_ankle: 0.9825577264707896, hip_adduction: 1.0003865755645112}
    pd_gains:
      upper_body: {kp: 36.83061490484246, kd: 1.1058713740452442}
      inter_leg: {kp: 28.028817926759952, kd: 0.24910175967144088}
      stance_knee: {kp: 39.621465009070924, kd: 1.2867208513938397}
      swing_knee: {kp: 2.6870784207670657, kd: 0.08510563905165976}
      stance_ankle: {kp: 34.38685280059548, kd: 0.4400156405251477}
      swing_ankle: {kp: 6.680994180823767, kd: 0.41352694673447815}
      hip_adduction: {kp: 15.623615557828384, kd: 1.1004439820961858}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13518532723222992, phi_a_st: 0.05177711033609401, dphi_b: -0.15188121369528457, dphi_k_st: 0.05295003547902857, dphi_k_sw: 0.10099433552046165, dphi_a_st: -0.09322657273513286, bias: -0.22912468360106963}
      inter_leg: {phi_t_st: 0.15356781409796574, phi_il: 0.054685282362075247, phi_k_st: 0.03356290560996377, phi_k_sw: -0.08032736992536858, phi_a_st: 0.030028807192325948, dphi_il: -0.24272896547499262, bias: 0.7042300722141122}
      stance_knee: {phi_k_st: -0.13082207811294785, dphi_k_st: 0.02919124639922505, bias: 0.12782249281367156}
      swing_knee: {phi_k_sw: 0.08730202571986374, dphi_k_sw: -0.016197760857133314, bias: -0.08588002543762642}
      stance_ankle: {phi_b: -0.01894332866042015, phi_k_st: -0.057232283631344735, phi_a_st: 0.1641655730637288, phi_a_sw: 0.1327569053767216, dphi_t_st: 0.03097911582915316, dphi_il: 0.07473219270934507, dphi_k_st: -0.1628476095495957, dphi_a_st: -0.002063214821145948, dphi_a_sw: 0.041907470018133934, bias: -0.3873067774694684}
      swing_ankle: {phi_a_sw: -0.057094933717003186, dphi_a_sw: 0.0312631752418875, bias: -0.03248240101642615}
      hip_adduction: {phi_a_st: 0.07207794926142219, dphi_a_st: 0.05308235076504321, phi_roll: -0.018017285260906894, phi_yaw: -0.07258277188420338, phi_add: 0.06838403017751168, dphi_roll: 0.29445726882683904, dphi_yaw: 0.06189717386574669, dphi_add: 0.07607263919001173, bias: 0.184709406451041}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9489205003487343, inter_leg: 1.0895557252326022, stance_knee: 1.0054209315516087, swing_knee: 1.0544621098970837, stance_ankle: 0.9989656294680384, swing_ankle: 0.9817313165085977, hip_adduction: 1.0105131690389502}
    pd_gains:
      upper_body: {kp: 36.84579074975295, kd: 1.095163134276586}
      inter_leg: {kp: 28.07159785354114, kd: 0.24315358774073373}
      stance_knee: {kp: 39.64292024654054, kd: 1.291338559915236}
      swing_knee: {kp: 2.6846871280538633, kd: 0.07679324018928527}
      stance_ankle: {kp: 34.394281683435054, kd: 0.46363192328024727}
      swing_ankle: {kp: 6.691734690141591, kd: 0.4234585870224943}
      hip_adduction: {kp: 15.567974414003528, kd: 1.1015751805470986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1589607984652006, phi_a_st: 0.08921191725902303, dphi_b: -0.14899679375287642, dphi_k_st: 0.06525591191272281, dphi_k_sw: 0.10874680168115418, dphi_a_st: -0.09158798293698962, bias: -0.22589458747101152}
      inter_leg: {phi_t_st: 0.17476426921658358, phi_il: 0.054589980376360946, phi_k_st: 0.029288881978280123, phi_k_sw: -0.07572582071256094, phi_a_st: 0.019646990601476882, dphi_il: -0.23874209291151607, bias: 0.7326686690672792}
      stance_knee: {phi_k_st: -0.13485929768359567, dphi_k_st: 0.07017548058630463, bias: 0.12847946275565789}
      swing_knee: {phi_k_sw: 0.08045265209460634, dphi_k_sw: -0.007719100849067523, bias: -0.08709754050926193}
      stance_ankle: {phi_b: -0.018811029604655354, phi_k_st: -0.06300066662259579, phi_a_st: 0.16219301811121478, phi_a_sw: 0.12660002260274814, dphi_t_st: 0.02297218261540482, dphi_il: 0.056897947795774804, dphi_k_st: -0.17423252110289875, dphi_a_st: -0.005382441204594153, dphi_a_sw: 0.05342797580336533, bias: -0.4010690994572439}
      swing_ankle: {phi_a_sw: -0.06494094963300723, dphi_a_sw: 0.017465143277493073, bias: -0.04517614388155707}
      hip_adduction: {phi_a_st: 0.09777475443821201, dphi_a_st: 0.05966166857276472, phi_roll: -0.008037420054032521, phi_yaw: -0.10268238357213491, phi_add: 0.11142342593372112, dphi_roll: 0.32013066811753915, dphi_yaw: 0.07433421917988285, dphi_add: 0.05160755718355945, bias: 0.16014606536961615}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9379727962282033, inter_leg: 1.1557853637547637, stance_knee: 0.9873121545453786, swing_knee: 1.0730113986948728, stance_ankle: 0.9771090511852972, swing_ankle: 0.9760521325733268, hip_adduction: 0.9997144632850069}
    pd_gains:
      upper_body: {kp: 36.855094075806875, kd: 1.1000272453112767}
      inter_leg: {kp: 28.07418349666701, kd: 0.31260448689467374}
      stance_knee: {kp: 39.65434394523133, kd: 1.2916141121633251}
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
      upper_body: {phi_b: 0.15402112371755658, phi_a_st: 0.08973618414014496, dphi_b: -0.1417269615462877, dphi_k_st: 0.07416420550629765, dphi_k_sw: 0.099864036778984, dphi_a_st: -0.07690213060297897, bias: -0.24190713511882053}
      inter_leg: {phi_t_st: 0.16076544876740392, phi_il: 0.08637919704942772, phi_k_st: 0.017630735383746772, phi_k_sw: -0.07272094985226032, phi_a_st: 0.03143856328385624, dphi_il: -0.26554195574241996, bias: 0.7338659433936217}
      stance_knee: {phi_k_st: -0.15479894606348066, dphi_k_st: 0.07603605764617466, bias: 0.09004713911918813}
      swing_knee: {phi_k_sw: 0.09359334917774954, dphi_k_sw: -0.04844874060170676, bias: -0.11270330723035406}
      stance_ankle: {phi_b: -0.02263379633478637, phi_k_st: -0.07524907701184802, phi_a_st: 0.17685164901650594, phi_a_sw: 0.1086886993612126, dphi_t_st: 0.04215521881671637, dphi_il: 0.08021341665590388, dphi_k_st: -0.16597060908617076, dphi_a_st: -0.0047019372507761895, dphi_a_sw: 0.0552100196371635, bias: -0.41807964840156797}
      swing_ankle: {phi_a_sw: -0.09863572105044023, dphi_a_sw: 0.02591194082726237, bias: -0.02221246411248147}
      hip_adduction: {phi_a_st: 0.07402888152179436, dphi_a_st: 0.03914679460872351, phi_roll: -0.014518278318418813, phi_yaw: -0.08343712302379923, phi_add: 0.1128588105131953, dphi_roll: 0.2647509323608996, dphi_yaw: 0.053335507020140734, dphi_add: 0.04451548362813578, bias: 0.18635084089634985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9172681835203399, inter_leg: 1.133669128975764, stance_knee: 0.9875542637848491, swing_knee: 1.021048651062822, stance_ankle: 1.008624967894321, swing_ankle: 0.9862393819379107, hip_adduction: 1.033581127310927}
    pd_gains:
      upper_body: {kp: 36.840136502124786, kd: 1.0829229024256173}
      inter_leg: {kp: 28.06388731389683, kd: 0.27375878896235323}
      stance_knee: {kp: 39.607932197847326, kd: 1.2589200795058662}
      swing_knee: {kp: 2.674508677251139, kd: 0.0670957613810969}
      stance_ankle: {kp: 34.44378902718725, kd: 0.4604545734538106}
      swing_ankle: {kp: 6.672710405060226, kd: 0.445028539836578}
      hip_adduction: {kp: 15.584247621220321, kd: 1.0847557840653463}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1466204476165259, phi_a_st: 0.07257726962186077, dphi_b: -0.12455248011508604, dphi_k_st: 0.07386282747909621, dphi_k_sw: 0.10517829210192471, dphi_a_st: -0.07162657707621213, bias: -0.2191554644735733}
      inter_leg: {phi_t_st: 0.14949394488393428, phi_il: 0.057993220581157544, phi_k_st: 0.007720860893161813, phi_k_sw: -0.08061707505127666, phi_a_st: 0.009305584846034002, dphi_il: -0.270319419152213, bias: 0.7419357360870844}
      stance_knee: {phi_k_st: -0.13195242254265221, dphi_k_st: 0.07640390474833968, bias: 0.11707632633239787}
      swing_knee: {phi_k_sw: 0.08582685686852719, dphi_k_sw: -0.0666727677914171, bias: -0.08835911607512875}
      stance_ankle: {phi_b: -0.02943614109786569, phi_k_st: -0.04751085753279302, phi_a_st: 0.14334328250151962, phi_a_sw: 0.12267771894521175, dphi_t_st: 0.0489964325768473, dphi_il: 0.07437326690199335, dphi_k_st: -0.1910657527334289, dphi_a_st: -0.0010105038725562363, dphi_a_sw: 0.060527058944477574, bias: -0.4104865399186755}
      swing_ankle: {phi_a_sw: -0.08155251748342757, dphi_a_sw: 0.04366044561281696, bias: -0.03544592485036901}
      hip_adduction: {phi_a_st: 0.06342886664058486, dphi_a_st: 0.05168404227936695, phi_roll: -0.036188210231278044, phi_yaw: -0.09681497269579627, phi_add: 0.10130929737966193, dphi_roll: 0.29814653035867855, dphi_yaw: 0.05887364841848361, dphi_add: 0.05052098702853483, bias: 0.1575523357919838}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304364197087993, inter_leg: 1.1013077861607636, stance_knee: 1.0084971959686901, swing_knee: 1.0329870944600223, stance_ankle: 1.0158177312420238, swing_ankle: 0.9854743957283054, hip_adduction: 0.9910411132549759}
    pd_gains:
      upper_body: {kp: 36.863606299823545, kd: 1.1049333391912382}
      inter_leg: {kp: 28.09787079917329, kd: 0.22711626747849165}
      stance_knee: {kp: 39.60445942397511, kd: 1.2898154879555321}
      swing_knee: {kp: 2.6800281043223255, kd: 0.0708307106542239}
      stance_ankle: {kp: 34.39262863074099, kd: 0.4683680889109539}
      swing_ankle: {kp: 6.683756370507493, kd: 0.45193083346470664}
      hip_adduction: {kp: 15.560240425514722, kd: 1.0891682543777446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13254925421981456, phi_a_st: 0.07096647073853593, dphi_b: -0.12270490190447261, dphi_k_st: 0.06437765750586309, dphi_k_sw: 0.1094680047291636, dphi_a_st: -0.09127550497020734, bias: -0.21294680639867228}
      inter_leg: {phi_t_st: 0.1391017161301306, phi_il: 0.06228926456415301, phi_k_st: 0.028350451626783412, phi_k_sw: -0.0499041236482223, phi_a_st: 0.018832589654494164, dphi_il: -0.24785518214746322, bias: 0.7046450199126444}
      stance_knee: {phi_k_st: -0.13100574233427523, dphi_k_st: 0.020408711543255034, bias: 0.13046609259443817}
      swing_knee: {phi_k_sw: 0.10145944419711492, dphi_k_sw: -0.010010133756435158, bias: -0.08278221336313434}
      stance_ankle: {phi_b: -0.012511653006845001, phi_k_st: -0.059345220493866375, phi_a_st: 0.1633115566436508, phi_a_sw: 0.14804680526043423, dphi_t_st: 0.020188642062123646, dphi_il: 0.08871878990485829, dphi_k_st: -0.18531892925454538, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.04391936175343184, bias: -0.40454151814068257}
      swing_ankle: {phi_a_sw: -0.04462715677756726, dphi_a_sw: 0.020024776412490338, bias: -0.041349992815315186}
      hip_adduction: {phi_a_st: 0.07441271413586746, dphi_a_st: 0.044440830400097366, phi_roll: -0.033527168105293596, phi_yaw: -0.09391793200861825, phi_add: 0.10591944813218492, dphi_roll: 0.28172201672755276, dphi_yaw: 0.06972399661707372, dphi_add: 0.04910163404177328, bias: 0.16408215223509967}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9377591348717425, inter_leg: 1.1241337079576197, stance_knee: 0.9614238325095842, swing_knee: 1.0511729533613585, stance_ankle: 1.0018633694322256, swing_ankle: 0.9944221621715169, hip_adduction: 0.9945805189310132}
    pd_gains:
      upper_body: {kp: 36.831487198505236, kd: 1.0995220498715559}
      inter_leg: {kp: 28.029527114698844, kd: 0.2510956518166862}
      stance_knee: {kp: 39.5924232323715, kd: 1.278218451207021}
      swing_knee: {kp: 2.6925337035365606, kd: 0.0702378528344172}
      stance_ankle: {kp: 34.41351936036862, kd: 0.43670861491523116}
      swing_ankle: {kp: 6.6978957395548475, kd: 0.4448600337201809}
      hip_adduction: {kp: 15.56429078532022, kd: 1.0929147199708333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13620830713735801, phi_a_st: 0.0639942390538397, dphi_b: -0.15321119813884745, dphi_k_st: 0.055572162195796214, dphi_k_sw: 0.10247711887189168, dphi_a_st: -0.09292191651138237, bias: -0.22041590210214598}
      inter_leg: {phi_t_st: 0.14530858817192874, phi_il: 0.06292969180505463, phi_k_st: 0.01185215029367128, phi_k_sw: -0.0667785148212368, phi_a_st: 0.035157652590632436, dphi_il: -0.24261183724405383, bias: 0.7230686538342214}
      stance_knee: {phi_k_st: -0.12432561966869698, dphi_k_st: 0.05638620909273878, bias: 0.11547703345019177}
      swing_knee: {phi_k_sw: 0.09165427834069323, dphi_k_sw: -0.05849963143256413, bias: -0.08515301661378767}
      stance_ankle: {phi_b: -0.010409992405350173, phi_k_st: -0.06426588137073792, phi_a_st: 0.14699158122902692, phi_a_sw: 0.11570936551683447, dphi_t_st: 0.04235061991937947, dphi_il: 0.0697209825885073, dphi_k_st: -0.14527887019212768, dphi_a_st: 0.001254197697795501, dphi_a_sw: 0.0539643458972317, bias: -0.41174498331473036}
      swing_ankle: {phi_a_sw: -0.10108598643081763, dphi_a_sw: 0.025330705164826647, bias: -0.036331222877997754}
      hip_adduction: {phi_a_st: 0.06986310546110262, dphi_a_st: 0.0709396817782043, phi_roll: -0.009698171280045605, phi_yaw: -0.0668848165280373, phi_add: 0.07164043584259004, dphi_roll: 0.30655224719755086, dphi_yaw: 0.06510705869842111, dphi_add: 0.05240538964483447, bias: 0.1762019754511221}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.947718354641083, inter_leg: 1.1347068274771897, stance_knee: 1.0108212023345429, swing_knee: 1.018612956848045, stance_ankle: 0.9648631000071871, swing_ankle: 0.9768390015874884, hip_adduction: 1.0108592574397364}
    pd_gains:
      upper_body: {kp: 36.843202766821776, kd: 1.1067787076219864}
      inter_leg: {kp: 28.09230853319011, kd: 0.2629923927697926}
      stance_knee: {kp: 39.63967143401343, kd: 1.2608531205438198}
      swing_knee: {kp: 2.6748296209109728, kd: 0.07163164211826294}
      stance_ankle: {kp: 34.43081370954005, kd: 0.43802924820905803}
      swing_ankle: {kp: 6.673878573779348, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.61824929978226, kd: 1.0615616748128947}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13354710376206033, phi_a_st: 0.08227563928728504, dphi_b: -0.14172660544974164, dphi_k_st: 0.07384754786912039, dphi_k_sw: 0.08682379665032032, dphi_a_st: -0.052351435996414945, bias: -0.23359564234289767}
      inter_leg: {phi_t_st: 0.14486833100223281, phi_il: 0.053043672713408645, phi_k_st: 0.03377995803108643, phi_k_sw: -0.08266785488255804, phi_a_st: 0.02447047467562471, dphi_il: -0.24465003634189147, bias: 0.7297534285837066}
      stance_knee: {phi_k_st: -0.13231591078695865, dphi_k_st: 0.020590027030051465, bias: 0.11589300459766329}
      swing_knee: {phi_k_sw: 0.0782903213591943, dphi_k_sw: -0.007877205612189964, bias: -0.12840410606439104}
      stance_ankle: {phi_b: -0.039840534973868524, phi_k_st: -0.03575956781494853, phi_a_st: 0.17358487098020806, phi_a_sw: 0.12765576512852014, dphi_t_st: 0.024536503007935032, dphi_il: 0.05829594041100388, dphi_k_st: -0.17120030850602558, dphi_a_st: -0.009322933172127661, dphi_a_sw: 0.04859972647119673, bias: -0.3996694274818903}
      swing_ankle: {phi_a_sw: -0.10640797272873845, dphi_a_sw: 0.0401340076079372, bias: -0.026096954957526508}
      hip_adduction: {phi_a_st: 0.062411985349412225, dphi_a_st: 0.03303915384704659, phi_roll: -0.02880616993789459, phi_yaw: -0.0898491593869279, phi_add: 0.05630244727349569, dphi_roll: 0.299546956415419, dphi_yaw: 0.051463857398215185, dphi_add: 0.04952287973470605, bias: 0.1644470813552313}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9574897526633587, inter_leg: 1.1390724546220075, stance_knee: 1.002578575718811, swing_knee: 1.0567639407925251, stance_ankle: 0.9614979685295189, swing_ankle: 0.9813927036492992, hip_adduction: 1.0024818337443608}
    pd_gains:
      upper_body: {kp: 36.83848751768919, kd: 1.1144490045943187}
      inter_leg: {kp: 28.018928079704317, kd: 0.2398733219863241}
      stance_knee: {kp: 39.63485021107554, kd: 1.2925840226763727}
      swing_knee: {kp: 2.6742757033300837, kd: 0.06523458190403206}
      stance_ankle: {kp: 34.426006897968826, kd: 0.4367062942255888}
      swing_ankle: {kp: 6.6762296559820244, kd: 0.44468650403685633}
      hip_adduction: {kp: 15.614448202176753, kd: 1.0908576303774367}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1261121538926168, phi_a_st: 0.05909951407113695, dphi_b: -0.11351276108814348, dphi_k_st: 0.07119763059920756, dphi_k_sw: 0.11437906155176104, dphi_a_st: -0.08386155081407687, bias: -0.23145044466463452}
      inter_leg: {phi_t_st: 0.15310631300763766, phi_il: 0.051204925191979264, phi_k_st: 0.039699724202852886, phi_k_sw: -0.07618798664327367, phi_a_st: 0.02563403524520158, dphi_il: -0.2366597055933253, bias: 0.7350588743521999}
      stance_knee: {phi_k_st: -0.13645781706514198, dphi_k_st: 0.015458468036333009, bias: 0.13141819630487242}
      swing_knee: {phi_k_sw: 0.09734295345518548, dphi_k_sw: -0.007896185259931732, bias: -0.13091214571156612}
      stance_ankle: {phi_b: -0.013369030602514665, phi_k_st: -0.07387833777029187, phi_a_st: 0.17641119482744225, phi_a_sw: 0.13099783536987258, dphi_t_st: 0.02653502424724575, dphi_il: 0.06498828045399287, dphi_k_st: -0.17301317047640236, dphi_a_st: 0.011319002825136856, dphi_a_sw: 0.04219726203321813, bias: -0.3989533942884353}
      swing_ankle: {phi_a_sw: -0.11119554883204272, dphi_a_sw: 0.05907672709651031, bias: -0.03112952261739685}
      hip_adduction: {phi_a_st: 0.08311327108155647, dphi_a_st: 0.05965261297971865, phi_roll: -0.009823986617384213, phi_yaw: -0.07629689296439501, phi_add: 0.05270149957807043, dphi_roll: 0.3057182207264765, dphi_yaw: 0.04508649205057555, dphi_add: 0.05573542403411862, bias: 0.16419756381880557}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9382647552419322, inter_leg: 1.1013077861607636, stance_knee: 1.0087249557878029, swing_knee: 1.0622360003107245, stance_ankle: 0.9684856500530684, swing_ankle: 0.9764764330134008, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.84659646986125, kd: 1.0717806353509962}
      inter_leg: {kp: 28.070908663116263, kd: 0.2561317528304221}
      stance_knee: {kp: 39.6417491777322, kd: 1.2637514911015189}
      swing_knee: {kp: 2.688408149596208, kd: 0.06996361869076874}
      stance_ankle: {kp: 34.42715247485436, kd: 0.4683915279778414}
      swing_ankle: {kp: 6.659680328407846, kd: 0.4444050784540477}
      hip_adduction: {kp: 15.571968014497346, kd: 1.1108104282348168}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12195189311363272, phi_a_st: 0.08889479298125477, dphi_b: -0.12159081563381208, dphi_k_st: 0.06437765750586309, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09062840520622331, bias: -0.21671462178292542}
      inter_leg: {phi_t_st: 0.15011686248556066, phi_il: 0.05015472818947939, phi_k_st: 0.03509704380768362, phi_k_sw: -0.04713573674742788, phi_a_st: 0.013296585933702205, dphi_il: -0.24291304316825377, bias: 0.7282821778538352}
      stance_knee: {phi_k_st: -0.11537172656230292, dphi_k_st: 0.0050745808519915125, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.007877205612189964, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.02742111890843747, phi_k_st: -0.06114525079993416, phi_a_st: 0.1708145631918364, phi_a_sw: 0.14365213134740296, dphi_t_st: 0.02461867952566874, dphi_il: 0.056455443612224036, dphi_k_st: -0.15807689751463982, dphi_a_st: 0.013630951636741176, dphi_a_sw: 0.04586937367612845, bias: -0.404917412397873}
      swing_ankle: {phi_a_sw: -0.06312177395282101, dphi_a_sw: 0.05284875269699645, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.07712576643181383, dphi_a_st: 0.08951643847554341, phi_roll: -0.007847556349070315, phi_yaw: -0.09195845393660053, phi_add: 0.06759922472467907, dphi_roll: 0.2603426792849063, dphi_yaw: 0.06420048005145518, dphi_add: 0.061504546738849204, bias: 0.16608568143194347}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9656950752869541, inter_leg: 1.1198152926657237, stance_knee: 0.9838805036866783, swing_knee: 1.0474051435854776, stance_ankle: 0.9656897685107102, swing_ankle: 0.9811724161574188, hip_adduction: 1.0406927566326627}
    pd_gains:
      upper_body: {kp: 36.846920426167, kd: 1.092697040331333}
      inter_leg: {kp: 28.072388802370103, kd: 0.2861138034545165}
      stance_knee: {kp: 39.609508010013315, kd: 1.2620027555308113}
      swing_knee: {kp: 2.697952228398822, kd: 0.07361662157966169}
      stance_ankle: {kp: 34.43911571257696, kd: 0.4686368209212731}
      swing_ankle: {kp: 6.683637080476082, kd: 0.4122433230599018}
      hip_adduction: {kp: 15.58608809881153, kd: 1.1098236587374024}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14129709544761526, phi_a_st: 0.09211893236594841, dphi_b: -0.1494277360452172, dphi_k_st: 0.08557488211758489, dphi_k_sw: 0.12031222040522925, dphi_a_st: -0.04609294746447398, bias: -0.20994972734253148}
      inter_leg: {phi_t_st: 0.15475289331313843, phi_il: 0.08137297819082573, phi_k_st: 0.015848885390760282, phi_k_sw: -0.046652343007645744, phi_a_st: 0.015464673735119991, dphi_il: -0.2542042174419714, bias: 0.703685742625919}
      stance_knee: {phi_k_st: -0.13660237816125317, dphi_k_st: 0.001998621520990768, bias: 0.12593856737362177}
      swing_knee: {phi_k_sw: 0.09475005842301405, dphi_k_sw: -0.025540716944842792, bias: -0.08754898630250206}
      stance_ankle: {phi_b: 0.007844079433796806, phi_k_st: -0.046227183003571086, phi_a_st: 0.1589186735512123, phi_a_sw: 0.14138205173547805, dphi_t_st: 0.05161922444109394, dphi_il: 0.06496197821415291, dphi_k_st: -0.1796489699387069, dphi_a_st: 0.017852769303218493, dphi_a_sw: 0.062412690553003816, bias: -0.3944561099283678}
      swing_ankle: {phi_a_sw: -0.07128905481415503, dphi_a_sw: 0.020092458520149185, bias: -0.007123805472032681}
      hip_adduction: {phi_a_st: 0.06425063287287529, dphi_a_st: 0.04025451365990872, phi_roll: -0.03682704399081835, phi_yaw: -0.0862730431238071, phi_add: 0.0872585654826437, dphi_roll: 0.29439483589787724, dphi_yaw: 0.054389242418361225, dphi_add: 0.036026861394283155, bias: 0.17601237392207308}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9032650543796908, inter_leg: 1.1498011709788625, stance_knee: 1.0307965114774529, swing_knee: 1.0565814246332568, stance_ankle: 0.9824612333379064, swing_ankle: 0.9497976399768392, hip_adduction: 1.0351110940586932}
    pd_gains:
      upper_body: {kp: 36.841518531607804, kd: 1.0956923471372209}
      inter_leg: {kp: 28.019618609488855, kd: 0.2654203169760326}
      stance_knee: {kp: 39.64027958021789, kd: 1.2836648238431914}
      swing_knee: {kp: 2.686331391833196, kd: 0.062380404132956216}
      stance_ankle: {kp: 34.44226306646013, kd: 0.4507187793527923}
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
      upper_body: {phi_b: 0.13662693404558585, phi_a_st: 0.08570825669430851, dphi_b: -0.1301826085491518, dphi_k_st: 0.043293912000951104, dphi_k_sw: 0.0795253061313658, dphi_a_st: -0.06720289515766974, bias: -0.229744686855381}
      inter_leg: {phi_t_st: 0.15206737791692784, phi_il: 0.05361850870307959, phi_k_st: 0.009199165924736267, phi_k_sw: -0.05004163250339402, phi_a_st: 0.007412630819720669, dphi_il: -0.23525517421382777, bias: 0.7265189453826671}
      stance_knee: {phi_k_st: -0.11372815158464866, dphi_k_st: 0.02737674783184181, bias: 0.11073292344178623}
      swing_knee: {phi_k_sw: 0.09583968489499388, dphi_k_sw: -0.07580617650240992, bias: -0.0709466986142563}
      stance_ankle: {phi_b: -0.012328978320053327, phi_k_st: -0.04885875419694603, phi_a_st: 0.17498572885439692, phi_a_sw: 0.1467324314817584, dphi_t_st: 0.03835391702381164, dphi_il: 0.08843035431092669, dphi_k_st: -0.1614803252315099, dphi_a_st: 0.011210408079243216, dphi_a_sw: 0.041257500442115125, bias: -0.41327374719505744}
      swing_ankle: {phi_a_sw: -0.045566547913703424, dphi_a_sw: 0.012906971074422893, bias: -0.01809599353826867}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.04124498165510266, phi_roll: -0.01785185244871326, phi_yaw: -0.08761193206711836, phi_add: 0.06693244009904124, dphi_roll: 0.3002867086457104, dphi_yaw: 0.05412715566762599, dphi_add: 0.04150591274149868, bias: 0.1628971971268852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9380674029073031, inter_leg: 1.1342633939562068, stance_knee: 1.0318022824791844, swing_knee: 1.053681041617771, stance_ankle: 1.019045619043132, swing_ankle: 1.0037123959678433, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.834496077058084, kd: 1.0999289496503555}
      inter_leg: {kp: 28.064165731281637, kd: 0.26458609777278413}
      stance_knee: {kp: 39.6098760575557, kd: 1.2763211718583503}
      swing_knee: {kp: 2.693178515516316, kd: 0.08400282142153848}
      stance_ankle: {kp: 34.39528024525275, kd: 0.4448611587597458}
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
      upper_body: {phi_b: 0.14212957765777884, phi_a_st: 0.06291020207317687, dphi_b: -0.1247190340080371, dphi_k_st: 0.05430092700040258, dphi_k_sw: 0.10374527351709996, dphi_a_st: -0.06429604886662676, bias: -0.20971865262323694}
      inter_leg: {phi_t_st: 0.13277097567439766, phi_il: 0.059579972362480485, phi_k_st: 0.00573641398646044, phi_k_sw: -0.0514074058152653, phi_a_st: 0.009311755003510105, dphi_il: -0.23648077884364205, bias: 0.7298204360026707}
      stance_knee: {phi_k_st: -0.12367009228469203, dphi_k_st: 0.02489290538600527, bias: 0.1201206457572307}
      swing_knee: {phi_k_sw: 0.08712148436693236, dphi_k_sw: -0.018646096993449744, bias: -0.0838495266160645}
      stance_ankle: {phi_b: -0.01579741794046705, phi_k_st: -0.05811374724686153, phi_a_st: 0.18296856145184998, phi_a_sw: 0.14984413486107806, dphi_t_st: 0.039823492279076486, dphi_il: 0.0785839086055295, dphi_k_st: -0.15236871098241683, dphi_a_st: -0.002927140686029315, dphi_a_sw: 0.0631490402014736, bias: -0.41013113539592433}
      swing_ankle: {phi_a_sw: -0.050173381433293, dphi_a_sw: 0.021952340164438557, bias: -0.03108931357484736}
      hip_adduction: {phi_a_st: 0.07685612239801501, dphi_a_st: 0.06565782782245114, phi_roll: -0.03925780585582193, phi_yaw: -0.09281009705360177, phi_add: 0.06270952614098146, dphi_roll: 0.29463979686515585, dphi_yaw: 0.06624456680728075, dphi_add: 0.06404456280932314, bias: 0.1676027468309421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1342633939562068, stance_knee: 0.9985679287003982, swing_knee: 1.0477998894491611, stance_ankle: 1.019045619043132, swing_ankle: 0.9955464321575326, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.85616633392153, kd: 1.0961139663995365}
      inter_leg: {kp: 28.08756047922617, kd: 0.26458609777278413}
      stance_knee: {kp: 39.6098760575557, kd: 1.260383246156625}
      swing_knee: {kp: 2.717730608797594, kd: 0.08663285284892745}
      stance_ankle: {kp: 34.4454902651479, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.4241920534690935}
      hip_adduction: {kp: 15.587649412024298, kd: 1.12496034717609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14212957765777884, phi_a_st: 0.07233813067340372, dphi_b: -0.1247190340080371, dphi_k_st: 0.039304079147168075, dphi_k_sw: 0.08066132056225901, dphi_a_st: -0.06807478547305863, bias: -0.20971865262323694}
      inter_leg: {phi_t_st: 0.13277097567439766, phi_il: 0.0586388005829532, phi_k_st: 0.00573641398646044, phi_k_sw: -0.050527925888372086, phi_a_st: 0.031596062968955445, dphi_il: -0.26136736111297637, bias: 0.7298204360026707}
      stance_knee: {phi_k_st: -0.13345392683602897, dphi_k_st: 0.07428408224019213, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.07275307742809227, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.02942446760004637, phi_k_st: -0.05811374724686153, phi_a_st: 0.18296856145184998, phi_a_sw: 0.14984413486107806, dphi_t_st: 0.02563019065625746, dphi_il: 0.0785839086055295, dphi_k_st: -0.1601301459819929, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.032483703932141526, bias: -0.41179779353765367}
      swing_ankle: {phi_a_sw: -0.043836382609297564, dphi_a_sw: 0.021952340164438557, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.07685612239801501, dphi_a_st: 0.04083071823899307, phi_roll: -0.03925780585582193, phi_yaw: -0.08431320521136652, phi_add: 0.03235505240198009, dphi_roll: 0.2633436926500421, dphi_yaw: 0.06624456680728075, dphi_add: 0.059632571537896466, bias: 0.1676027468309421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9701907507872832, inter_leg: 1.1417555872164804, stance_knee: 0.9868662774933976, swing_knee: 1.0579125271562577, stance_ankle: 0.965208492157822, swing_ankle: 0.9918972601232834, hip_adduction: 1.0322194791585206}
    pd_gains:
      upper_body: {kp: 36.84931411793396, kd: 1.0960664967434282}
      inter_leg: {kp: 28.077805294110128, kd: 0.249056972064594}
      stance_knee: {kp: 39.61041712876175, kd: 1.2603923701844548}
      swing_knee: {kp: 2.686603572213871, kd: 0.07259609223554689}
      stance_ankle: {kp: 34.381878260298, kd: 0.476248918648461}
      swing_ankle: {kp: 6.682974943565607, kd: 0.4306799522877081}
      hip_adduction: {kp: 15.6186008853695, kd: 1.097872615083816}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13050717662744304, phi_a_st: 0.055949034275872334, dphi_b: -0.15131051027369957, dphi_k_st: 0.08245883580706503, dphi_k_sw: 0.1158902167616013, dphi_a_st: -0.08658684432266422, bias: -0.21136988387875347}
      inter_leg: {phi_t_st: 0.16136906877215307, phi_il: 0.04771103125227198, phi_k_st: 0.024252660997983178, phi_k_sw: -0.07135832678989437, phi_a_st: 0.030608711975112734, dphi_il: -0.24298544807546324, bias: 0.697226540430667}
      stance_knee: {phi_k_st: -0.13543469561673088, dphi_k_st: 0.030261219011037493, bias: 0.11790907116319894}
      swing_knee: {phi_k_sw: 0.08851495564527195, dphi_k_sw: -0.012785094823995848, bias: -0.08833533399279547}
      stance_ankle: {phi_b: 0.0024853649977480325, phi_k_st: -0.05983425420861845, phi_a_st: 0.1547559593914599, phi_a_sw: 0.13866140723752363, dphi_t_st: 0.053721207236364484, dphi_il: 0.07421482802005293, dphi_k_st: -0.183636892638168, dphi_a_st: -0.011871411099146672, dphi_a_sw: 0.04025848683837557, bias: -0.39955680209307365}
      swing_ankle: {phi_a_sw: -0.05876284322245896, dphi_a_sw: 0.020402020230023153, bias: -0.03655061993665988}
      hip_adduction: {phi_a_st: 0.06779877051093, dphi_a_st: 0.05127532170386935, phi_roll: -0.04100661558133571, phi_yaw: -0.06495791850687155, phi_add: 0.06990954198125475, dphi_roll: 0.29029040092957686, dphi_yaw: 0.060831197698194055, dphi_add: 0.07066051265350337, bias: 0.18387274385664176}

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
    learning_rates: {upper_body: 0.9398633965780261, inter_leg: 1.1517217618594033, stance_knee: 0.9980904302540501, swing_knee: 1.0671131245491936, stance_ankle: 0.9623208354743269, swing_ankle: 0.9856303013790338, hip_adduction: 0.9965479023839534}
    pd_gains:
      upper_body: {kp: 36.857054384767864, kd: 1.0968119440531308}
      inter_leg: {kp: 28.07677280823502, kd: 0.24093731894001028}
      stance_knee: {kp: 39.645574523215686, kd: 1.259358989035389}
      swing_knee: {kp: 2.6755349088676854, kd: 0.07039969702607395}
      stance_ankle: {kp: 34.42730302625577, kd: 0.42672473029004726}
      swing_ankle: {kp: 6.655451269867976, kd: 0.4526182479858851}
      hip_adduction: {kp: 15.57552769659384, kd: 1.10509042775203}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12849139856511288, phi_a_st: 0.09277914730847017, dphi_b: -0.11358379859624346, dphi_k_st: 0.07876052942835357, dphi_k_sw: 0.10675581171478596, dphi_a_st: -0.07675773417658581, bias: -0.2361779151148805}
      inter_leg: {phi_t_st: 0.15409093688207365, phi_il: 0.05430913537194193, phi_k_st: 0.030666763884898345, phi_k_sw: -0.08253135928595165, phi_a_st: 0.01741060552230968, dphi_il: -0.25312843417831127, bias: 0.7261006758880959}
      stance_knee: {phi_k_st: -0.13272789689116626, dphi_k_st: 0.028872926980467627, bias: 0.12969451687603248}
      swing_knee: {phi_k_sw: 0.09318912990531834, dphi_k_sw: 0.0021901681626208536, bias: -0.08199434273343999}
      stance_ankle: {phi_b: -0.009449198757914182, phi_k_st: -0.0468276702613116, phi_a_st: 0.16990952310013058, phi_a_sw: 0.12495781911389131, dphi_t_st: 0.04326842247027795, dphi_il: 0.05679663123103509, dphi_k_st: -0.16037698240577392, dphi_a_st: -0.019177803364534868, dphi_a_sw: 0.03342531780276697, bias: -0.40102942409327785}
      swing_ankle: {phi_a_sw: -0.05674781285499419, dphi_a_sw: 0.05052783024433002, bias: -0.030130527609096264}
      hip_adduction: {phi_a_st: 0.08616360213812677, dphi_a_st: 0.08471441152051401, phi_roll: -0.01852315352482109, phi_yaw: -0.08255449031218413, phi_add: 0.09803866285723693, dphi_roll: 0.2614514652834417, dphi_yaw: 0.07092577199270965, dphi_add: 0.06617880783092202, bias: 0.14095961493949696}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9395224452618356, inter_leg: 1.1572701112751633, stance_knee: 1.0110342620051251, swing_knee: 1.068924594628326, stance_ankle: 0.9794109532690197, swing_ankle: 0.9742702867178223, hip_adduction: 0.9872491558687586}
    pd_gains:
      upper_body: {kp: 36.85935583243024, kd: 1.0944339334017597}
      inter_leg: {kp: 28.012974572599923, kd: 0.2345425855847445}
      stance_knee: {kp: 39.642301807606344, kd: 1.27496512708936}
      swing_knee: {kp: 2.6693337303997584, kd: 0.07054569357565472}
      stance_ankle: {kp: 34.43338064806969, kd: 0.4266820049486999}
      swing_ankle: {kp: 6.655295144469476, kd: 0.445331307695927}
      hip_adduction: {kp: 15.569019144467562, kd: 1.1016219708423125}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14421853508944557, phi_a_st: 0.093070652064074, dphi_b: -0.16166539090068388, dphi_k_st: 0.08202183231640087, dphi_k_sw: 0.10090844699963399, dphi_a_st: -0.07220046331832515, bias: -0.24789415200167547}
      inter_leg: {phi_t_st: 0.1440491092481632, phi_il: 0.05891742536057118, phi_k_st: 0.018955745895448947, phi_k_sw: -0.03933268788217914, phi_a_st: 0.03564943644519184, dphi_il: -0.26373540889890884, bias: 0.7287277070009336}
      stance_knee: {phi_k_st: -0.12937093596723376, dphi_k_st: 0.02761284274268108, bias: 0.13713339768264465}
      swing_knee: {phi_k_sw: 0.08187387006869383, dphi_k_sw: -0.0064479582448010095, bias: -0.07672032562975505}
      stance_ankle: {phi_b: -0.01939629187051297, phi_k_st: -0.06375021042639148, phi_a_st: 0.16082753778345318, phi_a_sw: 0.12607481637273335, dphi_t_st: 0.03907738564228775, dphi_il: 0.06490862584557329, dphi_k_st: -0.16282605438090655, dphi_a_st: -0.021338693334257745, dphi_a_sw: 0.037454944049129205, bias: -0.3922900946104887}
      swing_ankle: {phi_a_sw: -0.04109493205688013, dphi_a_sw: 0.04328075639504534, bias: -0.04423020851176813}
      hip_adduction: {phi_a_st: 0.06234177683232703, dphi_a_st: 0.03733740983109314, phi_roll: -0.023320628850452784, phi_yaw: -0.08539516368811496, phi_add: 0.10303063672752964, dphi_roll: 0.2680041190668711, dphi_yaw: 0.03616226129885864, dphi_add: 0.0754681076620836, bias: 0.1384608109828469}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1336021412282151, stance_knee: 0.9985679287003982, swing_knee: 1.0726540659894772, stance_ankle: 1.0177753426182787, swing_ankle: 0.9933678881985585, hip_adduction: 1.034907487806271}
    pd_gains:
      upper_body: {kp: 36.843343530629106, kd: 1.0961139663995365}
      inter_leg: {kp: 28.08756047922617, kd: 0.30003240986378676}
      stance_knee: {kp: 39.60726946005684, kd: 1.265526456122158}
      swing_knee: {kp: 2.675964511849287, kd: 0.086572119316323}
      stance_ankle: {kp: 34.43608815457262, kd: 0.45574631842663715}
      swing_ankle: {kp: 6.6970077552430185, kd: 0.4282479973440566}
      hip_adduction: {kp: 15.620314515758427, kd: 1.0548408896292172}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1533397026227375, phi_a_st: 0.0930155567478926, dphi_b: -0.11201616727273507, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.08066132056225901, dphi_a_st: -0.0846020169062725, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.14137299062537179, phi_il: 0.0586388005829532, phi_k_st: 0.010963860555329084, phi_k_sw: -0.04726873757987096, phi_a_st: 0.0011176326944509155, dphi_il: -0.254722053038357, bias: 0.7143680078625007}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.10332612386973755, dphi_k_sw: -0.07588957630466156, bias: -0.11592132696084914}
      stance_ankle: {phi_b: -0.027531534425909814, phi_k_st: -0.07380662482869149, phi_a_st: 0.17759529934735463, phi_a_sw: 0.14326541733871873, dphi_t_st: 0.03556471977598308, dphi_il: 0.07077483886176182, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.005285236744934509, dphi_a_sw: 0.032483703932141526, bias: -0.39864864447950515}
      swing_ankle: {phi_a_sw: -0.048639068796656824, dphi_a_sw: 0.023949156760970786, bias: -0.0041275949099272265}
      hip_adduction: {phi_a_st: 0.07596518861358288, dphi_a_st: 0.04083071823899307, phi_roll: -0.03470309161143094, phi_yaw: -0.09864118875267829, phi_add: 0.06833164934900723, dphi_roll: 0.2633436926500421, dphi_yaw: 0.06687492106112479, dphi_add: 0.059632571537896466, bias: 0.16465159109288494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9163136732708349, inter_leg: 1.1358697419029804, stance_knee: 1.007564949662018, swing_knee: 1.0477998894491611, stance_ankle: 1.019045619043132, swing_ankle: 0.9840105665725075, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.85616633392153, kd: 1.0999289496503555}
      inter_leg: {kp: 28.064165731281637, kd: 0.26104553604243314}
      stance_knee: {kp: 39.598095853186194, kd: 1.2766205972510316}
      swing_knee: {kp: 2.6904384646232424, kd: 0.08663285284892745}
      stance_ankle: {kp: 34.4454902651479, kd: 0.44647498519261697}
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
      upper_body: {phi_b: 0.13011466485353573, phi_a_st: 0.07233813067340372, dphi_b: -0.1247190340080371, dphi_k_st: 0.039304079147168075, dphi_k_sw: 0.10932106076365715, dphi_a_st: -0.06429604886662676, bias: -0.20971865262323694}
      inter_leg: {phi_t_st: 0.1433337094964055, phi_il: 0.057002646695339915, phi_k_st: 0.00573641398646044, phi_k_sw: -0.0514074058152653, phi_a_st: 0.009311755003510105, dphi_il: -0.24472192810404794, bias: 0.7298204360026707}
      stance_knee: {phi_k_st: -0.13345392683602897, dphi_k_st: 0.03052812590316044, bias: 0.11917482104864677}
      swing_knee: {phi_k_sw: 0.08712148436693236, dphi_k_sw: -0.07275307742809227, bias: -0.12432007714841423}
      stance_ankle: {phi_b: -0.029362464378239042, phi_k_st: -0.0801253944523631, phi_a_st: 0.16658976354741514, phi_a_sw: 0.14984413486107806, dphi_t_st: 0.02563019065625746, dphi_il: 0.0785839086055295, dphi_k_st: -0.15236871098241683, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.0631490402014736, bias: -0.41179779353765367}
      swing_ankle: {phi_a_sw: -0.050173381433293, dphi_a_sw: 0.021952340164438557, bias: -0.03108931357484736}
      hip_adduction: {phi_a_st: 0.07685612239801501, dphi_a_st: 0.058301838573659184, phi_roll: -0.03925780585582193, phi_yaw: -0.09281009705360177, phi_add: 0.03235505240198009, dphi_roll: 0.29859106363624055, dphi_yaw: 0.06109502621124425, dphi_add: 0.061369628933269485, bias: 0.15353447805366874}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9304364197087993, inter_leg: 1.1445003750350613, stance_knee: 0.9739956763819367, swing_knee: 1.0329870944600223, stance_ankle: 0.9753640589298568, swing_ankle: 0.9873292366718532, hip_adduction: 0.9910411132549759}
    pd_gains:
      upper_body: {kp: 36.863606299823545, kd: 1.1049333391912382}
      inter_leg: {kp: 28.019618609488855, kd: 0.24845758395755532}
      stance_knee: {kp: 39.60445942397511, kd: 1.2683973470657715}
      swing_knee: {kp: 2.6846160095402083, kd: 0.08645282979267768}
      stance_ankle: {kp: 34.390250408145846, kd: 0.4507187793527923}
      swing_ankle: {kp: 6.690570402805901, kd: 0.4350692697643497}
      hip_adduction: {kp: 15.622958772114812, kd: 1.0891682543777446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13254925421981456, phi_a_st: 0.07096647073853593, dphi_b: -0.12237988176625934, dphi_k_st: 0.07106850771316801, dphi_k_sw: 0.0967694717601918, dphi_a_st: -0.09486935498515114, bias: -0.229744686855381}
      inter_leg: {phi_t_st: 0.15206737791692784, phi_il: 0.06228926456415301, phi_k_st: 0.0416352718250084, phi_k_sw: -0.03634479859770484, phi_a_st: 0.013926572983670407, dphi_il: -0.24785518214746322, bias: 0.7168324707204828}
      stance_knee: {phi_k_st: -0.13766082072857921, dphi_k_st: 0.020408711543255034, bias: 0.12350354747638034}
      swing_knee: {phi_k_sw: 0.10145944419711492, dphi_k_sw: -0.0261828566147562, bias: -0.08278221336313434}
      stance_ankle: {phi_b: -0.012511653006845001, phi_k_st: -0.08017291145864941, phi_a_st: 0.17990968380468703, phi_a_sw: 0.14804680526043423, dphi_t_st: 0.047992214865096174, dphi_il: 0.08843035431092669, dphi_k_st: -0.18531892925454538, dphi_a_st: -0.008606465905670407, dphi_a_sw: 0.03992489995598657, bias: -0.3945356188988979}
      swing_ankle: {phi_a_sw: -0.045566547913703424, dphi_a_sw: 0.028137581741512534, bias: -0.041349992815315186}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.05708587765897694, phi_roll: -0.033527168105293596, phi_yaw: -0.09391793200861825, phi_add: 0.06905487279950806, dphi_roll: 0.3002867086457104, dphi_yaw: 0.07751295546656074, dphi_add: 0.06944091857311312, bias: 0.1628971971268852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9132446767416362, inter_leg: 1.123053068521336, stance_knee: 1.0318022824791844, swing_knee: 1.035616430529728, stance_ankle: 0.9957781252446319, swing_ankle: 0.9869752904817716, hip_adduction: 1.0061171542758127}
    pd_gains:
      upper_body: {kp: 36.85616633392153, kd: 1.0999289496503555}
      inter_leg: {kp: 28.081568265605434, kd: 0.26458609777278413}
      stance_knee: {kp: 39.6098760575557, kd: 1.260383246156625}
      swing_knee: {kp: 2.6888799480947996, kd: 0.08663285284892745}
      stance_ankle: {kp: 34.41316567140791, kd: 0.4432827642569728}
      swing_ankle: {kp: 6.684601436327763, kd: 0.4302356298373197}
      hip_adduction: {kp: 15.55271508483023, kd: 1.12496034717609}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13215545930852388, phi_a_st: 0.07233813067340372, dphi_b: -0.1247190340080371, dphi_k_st: 0.06252791161279497, dphi_k_sw: 0.10200281541892389, dphi_a_st: -0.06691164744721168, bias: -0.20971865262323694}
      inter_leg: {phi_t_st: 0.13277097567439766, phi_il: 0.06802496593714584, phi_k_st: 0.00573641398646044, phi_k_sw: -0.07612140819998252, phi_a_st: 0.018469684797605853, dphi_il: -0.23648077884364205, bias: 0.7269313360802268}
      stance_knee: {phi_k_st: -0.10970983143274177, dphi_k_st: 0.06543774152222935, bias: 0.11917482104864677}
      swing_knee: {phi_k_sw: 0.08712148436693236, dphi_k_sw: -0.07275307742809227, bias: -0.08859271732687879}
      stance_ankle: {phi_b: -0.035895404435690885, phi_k_st: -0.05279276503938059, phi_a_st: 0.15645068899946324, phi_a_sw: 0.14984413486107806, dphi_t_st: 0.02563019065625746, dphi_il: 0.0785839086055295, dphi_k_st: -0.15236871098241683, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.04429075272618652, bias: -0.41389143223414515}
      swing_ankle: {phi_a_sw: -0.09080191395604756, dphi_a_sw: 0.05675334924762336, bias: -0.03108931357484736}
      hip_adduction: {phi_a_st: 0.06431195860896897, dphi_a_st: 0.03708507282674426, phi_roll: -0.03925780585582193, phi_yaw: -0.08921822705742008, phi_add: 0.11586310488472605, dphi_roll: 0.29463979686515585, dphi_yaw: 0.06648931682819938, dphi_add: 0.052494150616095074, bias: 0.1676027468309421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9178202535794987, inter_leg: 1.1317029814971244, stance_knee: 1.0260724682740134, swing_knee: 1.054691681692399, stance_ankle: 1.019475555168327, swing_ankle: 0.9743108600276924, hip_adduction: 1.006537804684867}
    pd_gains:
      upper_body: {kp: 36.85228444427441, kd: 1.1058898691336179}
      inter_leg: {kp: 28.07406999995126, kd: 0.25415052907193625}
      stance_knee: {kp: 39.59183089833759, kd: 1.2690455030994867}
      swing_knee: {kp: 2.68817277036703, kd: 0.0644668442890427}
      stance_ankle: {kp: 34.4460479747869, kd: 0.4587520585289194}
      swing_ankle: {kp: 6.687562555933111, kd: 0.44315637271515157}
      hip_adduction: {kp: 15.574196412524403, kd: 1.1154388097391978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13174609206149426, phi_a_st: 0.06540057998265954, dphi_b: -0.12084831725233969, dphi_k_st: 0.04854143603665416, dphi_k_sw: 0.10040311950633343, dphi_a_st: -0.09203443387294327, bias: -0.2323588074070315}
      inter_leg: {phi_t_st: 0.15680193577865167, phi_il: 0.056615131355675224, phi_k_st: 0.011890111973879975, phi_k_sw: -0.05417692896016451, phi_a_st: 0.00021363197878396072, dphi_il: -0.24094178081808668, bias: 0.7202231181692732}
      stance_knee: {phi_k_st: -0.13428594674848282, dphi_k_st: 0.020710439220975017, bias: 0.12594099026665584}
      swing_knee: {phi_k_sw: 0.09420294540112693, dphi_k_sw: -0.08735977712118373, bias: -0.08302026886447739}
      stance_ankle: {phi_b: -0.030347356816007993, phi_k_st: -0.05453821454722105, phi_a_st: 0.15280173410714576, phi_a_sw: 0.14152081405253497, dphi_t_st: 0.02183082635846563, dphi_il: 0.0589069628578576, dphi_k_st: -0.15828706553550853, dphi_a_st: 0.0003506321231377201, dphi_a_sw: 0.04906988753822654, bias: -0.41242105693159}
      swing_ankle: {phi_a_sw: -0.04219176272340607, dphi_a_sw: 0.029419065916288636, bias: -0.030582330576310796}
      hip_adduction: {phi_a_st: 0.08358562859103266, dphi_a_st: 0.07900045085960927, phi_roll: -0.03328437100297742, phi_yaw: -0.07899477961366606, phi_add: 0.04486438805572461, dphi_roll: 0.2678982156526015, dphi_yaw: 0.06184179729289209, dphi_add: 0.04327059384892051, bias: 0.16695000902969565}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.8877097788090682, inter_leg: 1.152955571179214, stance_knee: 1.0069265993140097, swing_knee: 1.0589597699222595, stance_ankle: 1.0209138693609185, swing_ankle: 0.9792163401669803, hip_adduction: 1.0316505220042922}
    pd_gains:
      upper_body: {kp: 36.85135693214889, kd: 1.1005585325138816}
      inter_leg: {kp: 28.021246594593286, kd: 0.24905021899785307}
      stance_knee: {kp: 39.60475374315569, kd: 1.2799674902225378}
      swing_knee: {kp: 2.685824857337414, kd: 0.08756774321779265}
      stance_ankle: {kp: 34.397370214517075, kd: 0.4312758474952763}
      swing_ankle: {kp: 6.672361577635498, kd: 0.4195000431805952}
      hip_adduction: {kp: 15.633142428686613, kd: 1.0564296022251567}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13760989083055372, phi_a_st: 0.08867730869309508, dphi_b: -0.13231573001036556, dphi_k_st: 0.04642943641996762, dphi_k_sw: 0.0742837078852518, dphi_a_st: -0.10344159686697245, bias: -0.23610719335725736}
      inter_leg: {phi_t_st: 0.14892316385402332, phi_il: 0.05115685204016055, phi_k_st: 0.003175492032433486, phi_k_sw: -0.08029286312185976, phi_a_st: 0.047117948901991995, dphi_il: -0.24259615638609822, bias: 0.7135588509785573}
      stance_knee: {phi_k_st: -0.12366514193472534, dphi_k_st: 0.032405330476531796, bias: 0.1280855568698581}
      swing_knee: {phi_k_sw: 0.09618498739039097, dphi_k_sw: -0.07328455198815308, bias: -0.13048130176637138}
      stance_ankle: {phi_b: -0.006966721026876447, phi_k_st: -0.05754399394365593, phi_a_st: 0.16924128383385395, phi_a_sw: 0.13596725013151362, dphi_t_st: 0.03839692012622289, dphi_il: 0.0659540762191139, dphi_k_st: -0.16671953833618258, dphi_a_st: -0.015052242874768244, dphi_a_sw: 0.03859719303562563, bias: -0.40977711640180026}
      swing_ankle: {phi_a_sw: -0.05977189291933132, dphi_a_sw: 0.008802096340224773, bias: -0.031193956346136347}
      hip_adduction: {phi_a_st: 0.0701344147011455, dphi_a_st: 0.07144735531655562, phi_roll: -0.03530412626648436, phi_yaw: -0.06634386634544366, phi_add: 0.09409796959474485, dphi_roll: 0.28124575329539847, dphi_yaw: 0.06283759195945499, dphi_add: 0.06548905442527114, bias: 0.15919321548795584}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9089992256745252, inter_leg: 1.1553611617541526, stance_knee: 1.0258629257503509, swing_knee: 1.0301542524075389, stance_ankle: 1.0070543242849936, swing_ankle: 0.9816303478951213, hip_adduction: 0.99668332909421}
    pd_gains:
      upper_body: {kp: 36.858188100176946, kd: 1.0919883645383877}
      inter_leg: {kp: 28.091972674723493, kd: 0.2655812863818283}
      stance_knee: {kp: 39.60098544165332, kd: 1.2863960015286557}
      swing_knee: {kp: 2.673416808412641, kd: 0.0896731877251082}
      stance_ankle: {kp: 34.40128400059204, kd: 0.42541562523799004}
      swing_ankle: {kp: 6.694228686303799, kd: 0.45987833908333353}
      hip_adduction: {kp: 15.621262479417224, kd: 1.091753017193141}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14347276304004028, phi_a_st: 0.07646651049094348, dphi_b: -0.12328947292169715, dphi_k_st: 0.06996039635054616, dphi_k_sw: 0.10190776591277233, dphi_a_st: -0.06863222721282511, bias: -0.2105505158243289}
      inter_leg: {phi_t_st: 0.1469978895910433, phi_il: 0.04641613234160499, phi_k_st: 0.03577121486041125, phi_k_sw: -0.06636409715087445, phi_a_st: 0.014786617110946393, dphi_il: -0.2346075840130867, bias: 0.7067817760222728}
      stance_knee: {phi_k_st: -0.11672838924542807, dphi_k_st: 0.01708171999639352, bias: 0.10333205207314822}
      swing_knee: {phi_k_sw: 0.0981253757381695, dphi_k_sw: -0.06814374779307146, bias: -0.07578358287191198}
      stance_ankle: {phi_b: -0.004744550068013146, phi_k_st: -0.07289274937520476, phi_a_st: 0.18359724274617428, phi_a_sw: 0.14753752509230972, dphi_t_st: 0.032974366943381746, dphi_il: 0.06419501957064169, dphi_k_st: -0.18742098749585992, dphi_a_st: -0.010845414026972726, dphi_a_sw: 0.03439325607828178, bias: -0.4109656578388873}
      swing_ankle: {phi_a_sw: -0.04437479222811729, dphi_a_sw: 0.02141931339105642, bias: -0.020918533458409407}
      hip_adduction: {phi_a_st: 0.07784439556925504, dphi_a_st: 0.05119951108427938, phi_roll: -0.03657230210380834, phi_yaw: -0.09114058533230983, phi_add: 0.07072902980624651, dphi_roll: 0.2776723003948254, dphi_yaw: 0.08601719066111793, dphi_add: 0.057552614658066784, bias: 0.1520866309039516}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.10825982964294, stance_knee: 0.9840639197709028, swing_knee: 1.0710462236414178, stance_ankle: 0.959149830025687, swing_ankle: 0.9856358242718275, hip_adduction: 1.0732292070012504}
    pd_gains:
      upper_body: {kp: 36.83182431442006, kd: 1.0869838997179222}
      inter_leg: {kp: 28.085493889748044, kd: 0.26159027609848995}
      stance_knee: {kp: 39.58962952336474, kd: 1.3048880718208529}
      swing_knee: {kp: 2.681974731041311, kd: 0.07795988155456168}
      stance_ankle: {kp: 34.439470423245346, kd: 0.4655556427215901}
      swing_ankle: {kp: 6.674207482988135, kd: 0.44638761732301585}
      hip_adduction: {kp: 15.568997330507218, kd: 1.1114538792336155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14844714150568114, phi_a_st: 0.09066570671241901, dphi_b: -0.12159081563381208, dphi_k_st: 0.06854997729334229, dphi_k_sw: 0.09790640243595751, dphi_a_st: -0.07486384795109224, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.14630797213764757, phi_il: 0.06481019638936225, phi_k_st: 0.0072515223721328044, phi_k_sw: -0.05801712521893133, phi_a_st: 0.013296585933702205, dphi_il: -0.2766105647448943, bias: 0.735979415271324}
      stance_knee: {phi_k_st: -0.12003917755868251, dphi_k_st: 0.0648581116995295, bias: 0.11059173328250269}
      swing_knee: {phi_k_sw: 0.08578808348256783, dphi_k_sw: -0.06836277751149358, bias: -0.09371795422291411}
      stance_ankle: {phi_b: -0.025887138485323882, phi_k_st: -0.06615899317092744, phi_a_st: 0.19517424110431267, phi_a_sw: 0.13848321386473345, dphi_t_st: 0.037703703210430144, dphi_il: 0.06516600502329147, dphi_k_st: -0.1502120577780246, dphi_a_st: -0.0003077599416264295, dphi_a_sw: 0.05279007219820567, bias: -0.41171678411502427}
      swing_ankle: {phi_a_sw: -0.11493351139732057, dphi_a_sw: 0.04487174148443287, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.02954931673493253, dphi_a_st: 0.12317417031877878, phi_roll: -0.0042355637640058875, phi_yaw: -0.09078626678866325, phi_add: 0.09969850859106488, dphi_roll: 0.3027931341831704, dphi_yaw: 0.06826211602406924, dphi_add: 0.05199953187249848, bias: 0.1940238648684276}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9726429567918202, inter_leg: 1.126149225279102, stance_knee: 1.0042473978629625, swing_knee: 1.057732220425321, stance_ankle: 0.9630620991530049, swing_ankle: 0.9743004396275445, hip_adduction: 1.0067302998121836}
    pd_gains:
      upper_body: {kp: 36.85312556211491, kd: 1.0617216951679693}
      inter_leg: {kp: 28.090235399665183, kd: 0.260508297850804}
      stance_knee: {kp: 39.66104949319716, kd: 1.2624708341748223}
      swing_knee: {kp: 2.701284884204272, kd: 0.08345622956396002}
      stance_ankle: {kp: 34.39182881335703, kd: 0.4141643459612533}
      swing_ankle: {kp: 6.6992032725164705, kd: 0.4307478357061506}
      hip_adduction: {kp: 15.562052402492593, kd: 1.0700095620085082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15134900797665454, phi_a_st: 0.09339835006427251, dphi_b: -0.1432102889510022, dphi_k_st: 0.07856137246389158, dphi_k_sw: 0.08782628593162455, dphi_a_st: -0.05446774321168507, bias: -0.24281892494674315}
      inter_leg: {phi_t_st: 0.14193412828099583, phi_il: 0.07934896149177463, phi_k_st: 0.020643652731434675, phi_k_sw: -0.06184879425462435, phi_a_st: 0.012848531036986516, dphi_il: -0.24257875521553782, bias: 0.736395884945133}
      stance_knee: {phi_k_st: -0.1311874747730974, dphi_k_st: 0.03372047875674966, bias: 0.11005585777503808}
      swing_knee: {phi_k_sw: 0.09092694718561344, dphi_k_sw: -0.050862759438125564, bias: -0.09633850635550763}
      stance_ankle: {phi_b: -0.045665873303932, phi_k_st: -0.05302755729819153, phi_a_st: 0.18809221861619382, phi_a_sw: 0.13965298003263502, dphi_t_st: 0.048251379994146366, dphi_il: 0.05238069981938714, dphi_k_st: -0.12118935882842781, dphi_a_st: -0.02736164970503841, dphi_a_sw: 0.03960730926811136, bias: -0.4236079766498241}
      swing_ankle: {phi_a_sw: -0.04409492278646154, dphi_a_sw: 0.04199836991133363, bias: -0.01380040027899186}
      hip_adduction: {phi_a_st: 0.05790688524334692, dphi_a_st: 0.037750142876337794, phi_roll: -0.028191337439279596, phi_yaw: -0.07972286773279239, phi_add: 0.11526483503966484, dphi_roll: 0.24206749950830683, dphi_yaw: 0.054713246217333686, dphi_add: 0.06104850010863358, bias: 0.1725761664346611}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9232574948137668, inter_leg: 1.1234066653220545, stance_knee: 1.0026133721241328, swing_knee: 1.0427379851462886, stance_ankle: 1.018904486279435, swing_ankle: 0.9879049767066849, hip_adduction: 1.0087431853495366}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.1024852140149377}
      inter_leg: {kp: 28.070908663116263, kd: 0.2737482271157162}
      stance_knee: {kp: 39.61481262260813, kd: 1.2637514911015189}
      swing_knee: {kp: 2.6790076955617463, kd: 0.08664118651900128}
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
      upper_body: {phi_b: 0.13157553472916128, phi_a_st: 0.08889479298125477, dphi_b: -0.1229230362414404, dphi_k_st: 0.05248838543266782, dphi_k_sw: 0.09920524549840676, dphi_a_st: -0.09062840520622331, bias: -0.21186560668777818}
      inter_leg: {phi_t_st: 0.12840123772781467, phi_il: 0.052438163292701796, phi_k_st: 0.005904216990534676, phi_k_sw: -0.07544521124631309, phi_a_st: 0.013296585933702205, dphi_il: -0.24291304316825377, bias: 0.7278401830142885}
      stance_knee: {phi_k_st: -0.12958150151682532, dphi_k_st: 0.06833330852320284, bias: 0.1318895760229391}
      swing_knee: {phi_k_sw: 0.09490393688383965, dphi_k_sw: -0.07453452725802313, bias: -0.08817718459147993}
      stance_ankle: {phi_b: -0.007461997881931358, phi_k_st: -0.05497725261627579, phi_a_st: 0.1802850156646945, phi_a_sw: 0.14549788223577306, dphi_t_st: 0.03676397702106543, dphi_il: 0.056455443612224036, dphi_k_st: -0.15807689751463982, dphi_a_st: -0.002654936282032193, dphi_a_sw: 0.04743852577716944, bias: -0.40167865061934094}
      swing_ankle: {phi_a_sw: -0.05305046926987483, dphi_a_sw: 0.0291547907788878, bias: -0.026046434635447625}
      hip_adduction: {phi_a_st: 0.07887720887275088, dphi_a_st: 0.06359635430420613, phi_roll: -0.027571652981323757, phi_yaw: -0.09195845393660053, phi_add: 0.05630244727349569, dphi_roll: 0.30446155016364207, dphi_yaw: 0.05507384177411035, dphi_add: 0.05923548874099675, bias: 0.16763899692850504}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9167990171341774, inter_leg: 1.148455409179452, stance_knee: 1.0103280562654706, swing_knee: 1.0532970019306345, stance_ankle: 0.9912239434003066, swing_ankle: 0.9906781656786733, hip_adduction: 1.0684595695820889}
    pd_gains:
      upper_body: {kp: 36.854775089895895, kd: 1.0959387950131345}
      inter_leg: {kp: 28.073932316223093, kd: 0.2601127098608772}
      stance_knee: {kp: 39.643046539230745, kd: 1.2938412150243923}
      swing_knee: {kp: 2.6846576592939497, kd: 0.06480425350130525}
      stance_ankle: {kp: 34.389150430796334, kd: 0.41538400288625155}
      swing_ankle: {kp: 6.670428391558961, kd: 0.4522406234922173}
      hip_adduction: {kp: 15.58535726036253, kd: 1.1086894318746583}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12131733573765033, phi_a_st: 0.07252524828807186, dphi_b: -0.1436231350699699, dphi_k_st: 0.06962312025558821, dphi_k_sw: 0.10651824785697223, dphi_a_st: -0.1020409851990673, bias: -0.2249807508729793}
      inter_leg: {phi_t_st: 0.14718467567147145, phi_il: 0.05484136614438119, phi_k_st: 0.033436780347269664, phi_k_sw: -0.07409270963903818, phi_a_st: 0.008649246642998524, dphi_il: -0.2730259716428971, bias: 0.7045378333908128}
      stance_knee: {phi_k_st: -0.15622774373900836, dphi_k_st: 0.02262513522308512, bias: 0.14072459090655406}
      swing_knee: {phi_k_sw: 0.09434357399929456, dphi_k_sw: -0.0017606167147874259, bias: -0.09934968787286688}
      stance_ankle: {phi_b: -0.024249564193889336, phi_k_st: -0.075823156373154, phi_a_st: 0.14418736576344043, phi_a_sw: 0.1349639120548933, dphi_t_st: 0.032799991048586954, dphi_il: 0.05914576589611707, dphi_k_st: -0.19238560926955459, dphi_a_st: 0.003920905809074612, dphi_a_sw: 0.04308778684089545, bias: -0.41765424249298483}
      swing_ankle: {phi_a_sw: -0.054903133682902304, dphi_a_sw: 0.04727352150767519, bias: -0.022655648180230227}
      hip_adduction: {phi_a_st: 0.06683216705387311, dphi_a_st: 0.04295705038207665, phi_roll: -0.023073585531543164, phi_yaw: -0.09649580137625935, phi_add: 0.11837232546156935, dphi_roll: 0.30762934570015465, dphi_yaw: 0.06724893672291661, dphi_add: 0.0421083944275403, bias: 0.16327275589163467}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396876674655583, inter_leg: 1.1336021412282151, stance_knee: 1.011936224403842, swing_knee: 1.0698638125689615, stance_ankle: 0.9834042288981178, swing_ankle: 0.9776879651030728, hip_adduction: 0.9949804182004681}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.1110748763188558}
      inter_leg: {kp: 28.089013219195554, kd: 0.2429377882072778}
      stance_knee: {kp: 39.64543868123469, kd: 1.2747213076533297}
      swing_knee: {kp: 2.675964511849287, kd: 0.07608995986224537}
      stance_ankle: {kp: 34.43017414448465, kd: 0.4251102118998325}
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
      upper_body: {phi_b: 0.11997979619991996, phi_a_st: 0.0877682717968584, dphi_b: -0.11201616727273507, dphi_k_st: 0.07063198271454124, dphi_k_sw: 0.10275480793725113, dphi_a_st: -0.07542636491231143, bias: -0.24164742431922975}
      inter_leg: {phi_t_st: 0.1521647219370129, phi_il: 0.05399359151683373, phi_k_st: 0.014883379474080565, phi_k_sw: -0.04061684487526865, phi_a_st: 0.03393021994989777, dphi_il: -0.254722053038357, bias: 0.7143680078625007}
      stance_knee: {phi_k_st: -0.13144301712675824, dphi_k_st: 0.03113413467267397, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.10332612386973755, dphi_k_sw: -0.016961213111797758, bias: -0.08677476470191635}
      stance_ankle: {phi_b: -0.018702475221701348, phi_k_st: -0.07380662482869149, phi_a_st: 0.17759529934735463, phi_a_sw: 0.12350138042116852, dphi_t_st: 0.019523446938128616, dphi_il: 0.09733043661643156, dphi_k_st: -0.19376087638058415, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.03424447223567932, bias: -0.39864864447950515}
      swing_ankle: {phi_a_sw: -0.04364321862512688, dphi_a_sw: 0.04621240866294045, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.06189494030412914, dphi_a_st: 0.04950299874472304, phi_roll: -0.0410520469055189, phi_yaw: -0.09864118875267829, phi_add: 0.06833164934900723, dphi_roll: 0.28118284001341737, dphi_yaw: 0.06687492106112479, dphi_add: 0.06601445585869561, bias: 0.14783279115838227}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9063861363801706, inter_leg: 1.1389616799462456, stance_knee: 1.0260397575277516, swing_knee: 1.0498859709316992, stance_ankle: 1.0175872828674635, swing_ankle: 1.0107807397748583, hip_adduction: 1.0405792701056373}
    pd_gains:
      upper_body: {kp: 36.84919583692552, kd: 1.0949837795927808}
      inter_leg: {kp: 28.05562314856362, kd: 0.24936743225631436}
      stance_knee: {kp: 39.60488309411341, kd: 1.2558946226103225}
      swing_knee: {kp: 2.678417138169424, kd: 0.08420940887645821}
      stance_ankle: {kp: 34.44629552958536, kd: 0.4473234089087654}
      swing_ankle: {kp: 6.695160368552452, kd: 0.4328116999294034}
      hip_adduction: {kp: 15.583018759836651, kd: 1.1264738263026444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1359637855788168, phi_a_st: 0.07413461664385682, dphi_b: -0.12636193112556832, dphi_k_st: 0.03217581583843786, dphi_k_sw: 0.10780527156481631, dphi_a_st: -0.06059198483065196, bias: -0.20582034666857418}
      inter_leg: {phi_t_st: 0.12661604446339858, phi_il: 0.05017729820553992, phi_k_st: 0.0022658271762820126, phi_k_sw: -0.05635639487747426, phi_a_st: 0.01427382890755546, dphi_il: -0.23681333264347168, bias: 0.7346687611203268}
      stance_knee: {phi_k_st: -0.14062530892911385, dphi_k_st: 0.06972920252864928, bias: 0.1215214855613114}
      swing_knee: {phi_k_sw: 0.09540185926688803, dphi_k_sw: -0.0706781953288486, bias: -0.13940224741228535}
      stance_ankle: {phi_b: -0.014457381584135455, phi_k_st: -0.056754346945659936, phi_a_st: 0.1829286163968657, phi_a_sw: 0.15057975178782965, dphi_t_st: 0.02514650999002503, dphi_il: 0.07218075610995707, dphi_k_st: -0.15396361284041718, dphi_a_st: -0.0014830936045278527, dphi_a_sw: 0.06390346067874242, bias: -0.41281710721605985}
      swing_ankle: {phi_a_sw: -0.051731816665485646, dphi_a_sw: 0.024952068760693773, bias: -0.03344604522684567}
      hip_adduction: {phi_a_st: 0.07230659054509245, dphi_a_st: 0.06230764338255959, phi_roll: -0.034540612691351315, phi_yaw: -0.09118236291096862, phi_add: 0.032952396781399794, dphi_roll: 0.29161378580508074, dphi_yaw: 0.06736281235406248, dphi_add: 0.06447088231326166, bias: 0.17756130635057477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9368783645443376, inter_leg: 1.14401773012218, stance_knee: 1.006064169710064, swing_knee: 1.0307826211597504, stance_ankle: 1.005420738076494, swing_ankle: 0.9724919837834763, hip_adduction: 0.9946571268498041}
    pd_gains:
      upper_body: {kp: 36.8544372361084, kd: 1.1101437493028263}
      inter_leg: {kp: 28.018834336385275, kd: 0.25678466424667185}
      stance_knee: {kp: 39.57924765787923, kd: 1.2696376548232782}
      swing_knee: {kp: 2.6752054359905544, kd: 0.07465881078486124}
      stance_ankle: {kp: 34.40109368826365, kd: 0.44980954476831636}
      swing_ankle: {kp: 6.674028640634739, kd: 0.4455293579489165}
      hip_adduction: {kp: 15.570373427672411, kd: 1.0895206506602537}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13851312828389442, phi_a_st: 0.0716041062741057, dphi_b: -0.11720817311454104, dphi_k_st: 0.05032745792228793, dphi_k_sw: 0.10057871555992547, dphi_a_st: -0.09063678025336458, bias: -0.21104095482343393}
      inter_leg: {phi_t_st: 0.15114370205114142, phi_il: 0.06161928758261168, phi_k_st: 0.02814674796047713, phi_k_sw: -0.04548097315667922, phi_a_st: 0.022631757270370416, dphi_il: -0.2618286931308769, bias: 0.7096306447868218}
      stance_knee: {phi_k_st: -0.13940773073766904, dphi_k_st: 0.018412994446622845, bias: 0.1262117685053731}
      swing_knee: {phi_k_sw: 0.08904350041013938, dphi_k_sw: -0.015751054978370222, bias: -0.13060446769029124}
      stance_ankle: {phi_b: -0.018454907729313866, phi_k_st: -0.053299243116212106, phi_a_st: 0.16310533296734286, phi_a_sw: 0.11242938370051914, dphi_t_st: 0.03666549183221758, dphi_il: 0.06414731123765466, dphi_k_st: -0.1571736178071027, dphi_a_st: 0.01637954369126232, dphi_a_sw: 0.04422556529074681, bias: -0.41122182689658765}
      swing_ankle: {phi_a_sw: -0.05413892613161145, dphi_a_sw: 0.049343608426259365, bias: -0.035808143071177884}
      hip_adduction: {phi_a_st: 0.07108341271118249, dphi_a_st: 0.05222652469177611, phi_roll: -0.017601670045085723, phi_yaw: -0.06984067056675372, phi_add: 0.05498306018570877, dphi_roll: 0.26845991669401886, dphi_yaw: 0.047748346489743305, dphi_add: 0.0625797601462993, bias: 0.1762111573026405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1364312668205356, stance_knee: 1.0110874949762167, swing_knee: 1.0518388502185618, stance_ankle: 1.0141374002945216, swing_ankle: 0.9857286013688548, hip_adduction: 0.9982604860382092}
    pd_gains:
      upper_body: {kp: 36.835714338414704, kd: 1.0961139663995365}
      inter_leg: {kp: 28.08756047922617, kd: 0.2525146301293766}
      stance_knee: {kp: 39.614964324633114, kd: 1.2832084967567912}
      swing_knee: {kp: 2.6893224523970107, kd: 0.08157582586153207}
      stance_ankle: {kp: 34.43608815457262, kd: 0.4439135088149514}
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
      upper_body: {phi_b: 0.13165590027025878, phi_a_st: 0.0930155567478926, dphi_b: -0.1549663579353683, dphi_k_st: 0.08041384903865592, dphi_k_sw: 0.10112336138974236, dphi_a_st: -0.09702548184006551, bias: -0.23459863232530423}
      inter_leg: {phi_t_st: 0.15583240889829397, phi_il: 0.05955315167594303, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07443126655740619, phi_a_st: 0.030857673440857162, dphi_il: -0.2484064150296961, bias: 0.72516763124159}
      stance_knee: {phi_k_st: -0.13065399989100795, dphi_k_st: 0.07263705163149031, bias: 0.12213188481778328}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.021210433771672872, bias: -0.08732184739681628}
      stance_ankle: {phi_b: -0.02942446760004637, phi_k_st: -0.06454791947739952, phi_a_st: 0.17657058895186506, phi_a_sw: 0.132488429306125, dphi_t_st: 0.03556471977598308, dphi_il: 0.07077483886176182, dphi_k_st: -0.1601301459819929, dphi_a_st: -0.005285236744934509, dphi_a_sw: 0.040741925911637174, bias: -0.4027633215589688}
      swing_ankle: {phi_a_sw: -0.049877390430125776, dphi_a_sw: 0.023432669824138167, bias: -0.03194652672641866}
      hip_adduction: {phi_a_st: 0.07464615468185642, dphi_a_st: 0.04083071823899307, phi_roll: -0.014670737550546903, phi_yaw: -0.08431320521136652, phi_add: 0.07194357399535335, dphi_roll: 0.28583093241216684, dphi_yaw: 0.049764677326721816, dphi_add: 0.059632571537896466, bias: 0.17116483393343898}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9340781562933836, inter_leg: 1.1421950888566343, stance_knee: 0.9984971276992989, swing_knee: 1.0271658849216738, stance_ankle: 1.0252957366497948, swing_ankle: 0.9856418707763976, hip_adduction: 1.0127511860078686}
    pd_gains:
      upper_body: {kp: 36.85970302995392, kd: 1.1013032745435076}
      inter_leg: {kp: 28.01833260575802, kd: 0.2697325171684798}
      stance_knee: {kp: 39.580772610949225, kd: 1.2702639615041262}
      swing_knee: {kp: 2.673223696738231, kd: 0.07657425916902266}
      stance_ankle: {kp: 34.3889438145134, kd: 0.4492581865550124}
      swing_ankle: {kp: 6.673008603056602, kd: 0.44710272913920746}
      hip_adduction: {kp: 15.565740941789809, kd: 1.0951315553960441}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14004025567246173, phi_a_st: 0.07482447593803158, dphi_b: -0.12064857878390003, dphi_k_st: 0.052029246245209305, dphi_k_sw: 0.10305087640479058, dphi_a_st: -0.09051021664448942, bias: -0.22241239590631168}
      inter_leg: {phi_t_st: 0.16323241793655915, phi_il: 0.05033212079078183, phi_k_st: 0.024097103857615897, phi_k_sw: -0.04860046451617687, phi_a_st: 0.029335579409909628, dphi_il: -0.2596180914150097, bias: 0.7095567940289691}
      stance_knee: {phi_k_st: -0.13390680676450067, dphi_k_st: 0.0245060507055036, bias: 0.13991984853778586}
      swing_knee: {phi_k_sw: 0.08213455096299044, dphi_k_sw: -0.015355364216763194, bias: -0.1375728829021894}
      stance_ankle: {phi_b: -0.0198790770923199, phi_k_st: -0.06389705903317527, phi_a_st: 0.16805744528751346, phi_a_sw: 0.10827168908524659, dphi_t_st: 0.01805621093206114, dphi_il: 0.06574563263193535, dphi_k_st: -0.15539875835372538, dphi_a_st: 0.009443124531185558, dphi_a_sw: 0.047134659899268294, bias: -0.4214784664985269}
      swing_ankle: {phi_a_sw: -0.05853290509141547, dphi_a_sw: 0.04877181072630781, bias: -0.030816315193235615}
      hip_adduction: {phi_a_st: 0.07904580176640068, dphi_a_st: 0.06188452957543765, phi_roll: -0.014784016067452145, phi_yaw: -0.06936828467506422, phi_add: 0.04757693003765616, dphi_roll: 0.2697950669808851, dphi_yaw: 0.05173841162654969, dphi_add: 0.06688217748432163, bias: 0.1615531314346085}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9276185180892603, inter_leg: 1.101513444643604, stance_knee: 1.0092989771465328, swing_knee: 1.0696944986061052, stance_ankle: 0.9590879940359868, swing_ankle: 0.9791859508137798, hip_adduction: 1.01364667589275}
    pd_gains:
      upper_body: {kp: 36.85105974160663, kd: 1.0748031543394077}
      inter_leg: {kp: 28.06485172810486, kd: 0.2729807592126484}
      stance_knee: {kp: 39.64298367535679, kd: 1.270546950382352}
      swing_knee: {kp: 2.6776539933718375, kd: 0.07102303522231183}
      stance_ankle: {kp: 34.451876283844065, kd: 0.46545400197129805}
      swing_ankle: {kp: 6.682914651487228, kd: 0.44448856214751187}
      hip_adduction: {kp: 15.58255320576834, kd: 1.1070555859419704}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12101615573258923, phi_a_st: 0.09058034214939573, dphi_b: -0.11757452082070734, dphi_k_st: 0.05946516920656965, dphi_k_sw: 0.10475121694650465, dphi_a_st: -0.09439181803122577, bias: -0.23525486063630766}
      inter_leg: {phi_t_st: 0.1507890472952386, phi_il: 0.04674961814427255, phi_k_st: 0.03147439066207916, phi_k_sw: -0.0759077331682577, phi_a_st: 0.019159809318904333, dphi_il: -0.25788903926237877, bias: 0.725386892777012}
      stance_knee: {phi_k_st: -0.13825001987405283, dphi_k_st: 0.022560664965483965, bias: 0.12795689902149307}
      swing_knee: {phi_k_sw: 0.1027392423938164, dphi_k_sw: -0.007707240356203962, bias: -0.08510533327696942}
      stance_ankle: {phi_b: -0.024505112942634348, phi_k_st: -0.04140894919103618, phi_a_st: 0.13627130676331498, phi_a_sw: 0.11957339643582653, dphi_t_st: 0.03928771410606044, dphi_il: 0.05860717600818652, dphi_k_st: -0.14834101702489202, dphi_a_st: 0.002433653342936452, dphi_a_sw: 0.04389165425617024, bias: -0.39494478096252905}
      swing_ankle: {phi_a_sw: -0.059344655764733585, dphi_a_sw: 0.050180133465897975, bias: -0.02567831773010799}
      hip_adduction: {phi_a_st: 0.07309491844027997, dphi_a_st: 0.09168393180897096, phi_roll: -0.02954950070035844, phi_yaw: -0.09667560160523897, phi_add: 0.057318975371477614, dphi_roll: 0.26492144279515745, dphi_yaw: 0.06743481575821236, dphi_add: 0.04734781009837524, bias: 0.17128435301757855}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9275869153934825, inter_leg: 1.0943565739292276, stance_knee: 0.9974029374827958, swing_knee: 1.0550694885289336, stance_ankle: 0.9709964891646155, swing_ankle: 0.9792337340904282, hip_adduction: 1.0136433260317936}
    pd_gains:
      upper_body: {kp: 36.85718595557767, kd: 1.0743880633436045}
      inter_leg: {kp: 28.061548098603254, kd: 0.2597454951834595}
      stance_knee: {kp: 39.64707295909129, kd: 1.264801336212316}
      swing_knee: {kp: 2.6763107747573716, kd: 0.0776321870707497}
      stance_ankle: {kp: 34.45294095140186, kd: 0.45757665573220085}
      swing_ankle: {kp: 6.690956623216577, kd: 0.4388013353699136}
      hip_adduction: {kp: 15.573294198571316, kd: 1.1127546571015177}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12866801708954212, phi_a_st: 0.09701633047390475, dphi_b: -0.1255725150956841, dphi_k_st: 0.06504506732651864, dphi_k_sw: 0.09509566146358862, dphi_a_st: -0.08211341967300496, bias: -0.21094883785861565}
      inter_leg: {phi_t_st: 0.14178122122910092, phi_il: 0.058397295186399995, phi_k_st: 0.018427896069276497, phi_k_sw: -0.08079507705970598, phi_a_st: -0.0075091939607251895, dphi_il: -0.28337962818166135, bias: 0.7172912663786786}
      stance_knee: {phi_k_st: -0.11146144266048032, dphi_k_st: 0.017125163735060414, bias: 0.1279123000123775}
      swing_knee: {phi_k_sw: 0.07592383321696893, dphi_k_sw: -0.07659366451123861, bias: -0.13934782270708118}
      stance_ankle: {phi_b: -0.017283661537660446, phi_k_st: -0.03501995518011849, phi_a_st: 0.15783430932873754, phi_a_sw: 0.11518215129698878, dphi_t_st: 0.03576473040063707, dphi_il: 0.0527203903632969, dphi_k_st: -0.18950220156668424, dphi_a_st: -0.009879735498619976, dphi_a_sw: 0.04189999791955662, bias: -0.4042393730875565}
      swing_ankle: {phi_a_sw: -0.03296428498161751, dphi_a_sw: 0.053433456060565994, bias: -0.02953430445949862}
      hip_adduction: {phi_a_st: 0.07184087462689993, dphi_a_st: 0.08492788179065888, phi_roll: -0.03134174660974658, phi_yaw: -0.0997331196667779, phi_add: 0.056140030285129254, dphi_roll: 0.29417143446936733, dphi_yaw: 0.0623145766856761, dphi_add: 0.04431885114402499, bias: 0.17410104491035408}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396640111996203, inter_leg: 1.1496529229023384, stance_knee: 0.9923759163157477, swing_knee: 1.030137518378048, stance_ankle: 0.9662316629825645, swing_ankle: 0.9844729966205845, hip_adduction: 1.06654297536004}
    pd_gains:
      upper_body: {kp: 36.861693023465826, kd: 1.0942107605401077}
      inter_leg: {kp: 28.07761423518718, kd: 0.27056822649359835}
      stance_knee: {kp: 39.60208580815891, kd: 1.2885683970254282}
      swing_knee: {kp: 2.6769252645636845, kd: 0.09115651086538568}
      stance_ankle: {kp: 34.43180054513013, kd: 0.4220059124008217}
      swing_ankle: {kp: 6.680808618561295, kd: 0.42504669453397287}
      hip_adduction: {kp: 15.58328368087609, kd: 1.1069115600455615}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1380052960957397, phi_a_st: 0.102148498772903, dphi_b: -0.14364504765505062, dphi_k_st: 0.08930368503950441, dphi_k_sw: 0.1157107881101869, dphi_a_st: -0.07544639138536688, bias: -0.21807990883719958}
      inter_leg: {phi_t_st: 0.15300313394135212, phi_il: 0.07774816772429452, phi_k_st: 0.02390631837940455, phi_k_sw: -0.06361340364969191, phi_a_st: 0.029025434130447798, dphi_il: -0.25238507417165795, bias: 0.6954347870288451}
      stance_knee: {phi_k_st: -0.15126421162315565, dphi_k_st: 0.08292149477878137, bias: 0.11287301529164588}
      swing_knee: {phi_k_sw: 0.09836558473748531, dphi_k_sw: -0.011853246777801536, bias: -0.07790379923405708}
      stance_ankle: {phi_b: -0.002340429535140489, phi_k_st: -0.05194654754610696, phi_a_st: 0.14934084747374554, phi_a_sw: 0.13780902601615466, dphi_t_st: 0.05431310293328817, dphi_il: 0.06825607113689648, dphi_k_st: -0.18785760687975586, dphi_a_st: -0.002872182164569548, dphi_a_sw: 0.04953962286070587, bias: -0.4143772954291942}
      swing_ankle: {phi_a_sw: -0.10181797378466864, dphi_a_sw: 0.019265621821913954, bias: -0.0210994784063683}
      hip_adduction: {phi_a_st: 0.07427525355143993, dphi_a_st: 0.036833237880264824, phi_roll: -0.01626601724486592, phi_yaw: -0.091027718034052, phi_add: 0.11924592370805961, dphi_roll: 0.30127500427738724, dphi_yaw: 0.06222636403953642, dphi_add: 0.07497435765321704, bias: 0.1752597811181784}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9332865707932003, inter_leg: 1.1393337698594153, stance_knee: 1.0138253635488392, swing_knee: 1.0169882549041647, stance_ankle: 1.0052122853536845, swing_ankle: 0.9742152478800851, hip_adduction: 0.9935311958864302}
    pd_gains:
      upper_body: {kp: 36.84024717441306, kd: 1.107591105782124}
      inter_leg: {kp: 28.089833441560415, kd: 0.27123525961858624}
      stance_knee: {kp: 39.588878980059896, kd: 1.2612368502472509}
      swing_knee: {kp: 2.6860133176153176, kd: 0.06476784091674567}
      stance_ankle: {kp: 34.39454072506825, kd: 0.42827765768529563}
      swing_ankle: {kp: 6.682780376909096, kd: 0.4401702857272558}
      hip_adduction: {kp: 15.574287301812452, kd: 1.0632840228812483}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13504203795802436, phi_a_st: 0.07703554365771845, dphi_b: -0.13802902453943403, dphi_k_st: 0.0647718636251648, dphi_k_sw: 0.0836765527096192, dphi_a_st: -0.05217563814454522, bias: -0.2477993407089726}
      inter_leg: {phi_t_st: 0.1487410380748655, phi_il: 0.07817382467494222, phi_k_st: 0.02764167831467192, phi_k_sw: -0.09594875097474534, phi_a_st: 0.019091052767005928, dphi_il: -0.2759979552881686, bias: 0.7348239588136469}
      stance_knee: {phi_k_st: -0.12181380491157254, dphi_k_st: 0.08077239056128584, bias: 0.11649816984492789}
      swing_knee: {phi_k_sw: 0.08515920308337709, dphi_k_sw: -0.04774738570166293, bias: -0.13347307162674005}
      stance_ankle: {phi_b: -0.0486560891393256, phi_k_st: -0.034495150229663395, phi_a_st: 0.15323204926068063, phi_a_sw: 0.11768385582915483, dphi_t_st: 0.041500835916185225, dphi_il: 0.05729640950124888, dphi_k_st: -0.18244908691887152, dphi_a_st: -0.02221638168685444, dphi_a_sw: 0.03785608627637231, bias: -0.4209635339515345}
      swing_ankle: {phi_a_sw: -0.05490992982268566, dphi_a_sw: 0.03927680754045224, bias: -0.029488649900634743}
      hip_adduction: {phi_a_st: 0.059772936898819594, dphi_a_st: 0.02776053841448211, phi_roll: -0.017183571326343027, phi_yaw: -0.09506594858897385, phi_add: 0.09367138944764784, dphi_roll: 0.27487684803645146, dphi_yaw: 0.06939009661035059, dphi_add: 0.03601666387060153, bias: 0.18013734356944477}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9261670191502969, inter_leg: 1.1417718770487364, stance_knee: 1.0113111804239558, swing_knee: 1.0598516488540466, stance_ankle: 0.9685614308854347, swing_ankle: 0.9866305176813208, hip_adduction: 0.9838713337600875}
    pd_gains:
      upper_body: {kp: 36.84986163553976, kd: 1.0754504940089225}
      inter_leg: {kp: 28.07916262382721, kd: 0.27100527486966836}
      stance_knee: {kp: 39.64664272063092, kd: 1.276086337842306}
      swing_knee: {kp: 2.6838600808740605, kd: 0.08516139934001567}
      stance_ankle: {kp: 34.449935139811906, kd: 0.43948287725206897}
      swing_ankle: {kp: 6.6865579423792525, kd: 0.4525209390689529}
      hip_adduction: {kp: 15.575719549226205, kd: 1.1062919428904932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12526720630901286, phi_a_st: 0.08803432981416875, dphi_b: -0.11028718182301721, dphi_k_st: 0.05984229299263591, dphi_k_sw: 0.0999400791378002, dphi_a_st: -0.087801315264267, bias: -0.2026499578946933}
      inter_leg: {phi_t_st: 0.1582596283267484, phi_il: 0.04400652629751517, phi_k_st: 0.017159768404803866, phi_k_sw: -0.054192989608845554, phi_a_st: 0.003605705918551137, dphi_il: -0.23937433086507842, bias: 0.7258408115678643}
      stance_knee: {phi_k_st: -0.1280296852127735, dphi_k_st: 0.018256817921122007, bias: 0.11997923735589706}
      swing_knee: {phi_k_sw: 0.09294426594454358, dphi_k_sw: -0.010839864644403377, bias: -0.087378650133854}
      stance_ankle: {phi_b: -0.0370362771137845, phi_k_st: -0.07960201310298429, phi_a_st: 0.16455606231969047, phi_a_sw: 0.1452839151531735, dphi_t_st: 0.03068902196743234, dphi_il: 0.06198759399123484, dphi_k_st: -0.1939818098278236, dphi_a_st: -0.0036916806631485453, dphi_a_sw: 0.07065063456452253, bias: -0.39983350759785463}
      swing_ankle: {phi_a_sw: -0.04391930806213121, dphi_a_sw: 0.056648704869616026, bias: -0.02906743826346268}
      hip_adduction: {phi_a_st: 0.07684534735432098, dphi_a_st: 0.05148955666791685, phi_roll: -0.03728148454811624, phi_yaw: -0.0968915786593255, phi_add: 0.054600339633735916, dphi_roll: 0.2610247480644369, dphi_yaw: 0.06743824958612524, dphi_add: 0.05534577032613169, bias: 0.1612663479856795}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9570068741134952, inter_leg: 1.1111267162552303, stance_knee: 1.000021156347994, swing_knee: 1.0787959476409288, stance_ankle: 0.9636731217815939, swing_ankle: 0.9684930960045226, hip_adduction: 1.0166282211920539}
    pd_gains:
      upper_body: {kp: 36.84082252421832, kd: 1.0793181622082146}
      inter_leg: {kp: 28.094278494484875, kd: 0.25765846800831427}
      stance_knee: {kp: 39.64855693739093, kd: 1.2958573184885873}
      swing_knee: {kp: 2.673987732912351, kd: 0.0953454583655797}
      stance_ankle: {kp: 34.43952840277031, kd: 0.4504899044099632}
      swing_ankle: {kp: 6.69749723851613, kd: 0.4155986484410769}
      hip_adduction: {kp: 15.561984628931466, kd: 1.1068637928766707}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14449073650909608, phi_a_st: 0.09692867081770182, dphi_b: -0.1306346476707137, dphi_k_st: 0.06574091168143939, dphi_k_sw: 0.08806063066851763, dphi_a_st: -0.09671832314639398, bias: -0.23740873866173562}
      inter_leg: {phi_t_st: 0.13718266780767308, phi_il: 0.07242599141907076, phi_k_st: 0.015754337159346085, phi_k_sw: -0.04921632203945675, phi_a_st: 0.001989815921606659, dphi_il: -0.2667922386563678, bias: 0.7409858516529138}
      stance_knee: {phi_k_st: -0.11903273476504472, dphi_k_st: 0.05919040422365184, bias: 0.12978065430260113}
      swing_knee: {phi_k_sw: 0.09767759939400142, dphi_k_sw: -0.08354791526644274, bias: -0.0948131742170173}
      stance_ankle: {phi_b: -0.020405019946833004, phi_k_st: -0.0670303186957247, phi_a_st: 0.17913623793198793, phi_a_sw: 0.14506079849106124, dphi_t_st: 0.0318472276146257, dphi_il: 0.061273051885820606, dphi_k_st: -0.15322501603065078, dphi_a_st: -0.03055728935673667, dphi_a_sw: 0.028369529858393153, bias: -0.40922812848034973}
      swing_ankle: {phi_a_sw: -0.12349136886292135, dphi_a_sw: 0.025036055985061173, bias: -0.01806536387610681}
      hip_adduction: {phi_a_st: 0.033972369292267615, dphi_a_st: 0.04084936757490428, phi_roll: -0.010083229933678219, phi_yaw: -0.09103747606024908, phi_add: 0.10337581553368137, dphi_roll: 0.31710541858456165, dphi_yaw: 0.05998149323946421, dphi_add: 0.05550273913057066, bias: 0.184992216813082}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9376259687245215, inter_leg: 1.1400419813548388, stance_knee: 1.0055611848043653, swing_knee: 1.0229825337639709, stance_ankle: 1.01612746523061, swing_ankle: 0.980946031085679, hip_adduction: 1.0024603413021587}
    pd_gains:
      upper_body: {kp: 36.85627977038319, kd: 1.1069478846537681}
      inter_leg: {kp: 28.027702221870104, kd: 0.26669486406378773}
      stance_knee: {kp: 39.60270700894998, kd: 1.2764612560834672}
      swing_knee: {kp: 2.673630008061031, kd: 0.0712118893618435}
      stance_ankle: {kp: 34.39981581310625, kd: 0.4497523783100541}
      swing_ankle: {kp: 6.673900714412561, kd: 0.4398730792125395}
      hip_adduction: {kp: 15.564240466071155, kd: 1.095032709771835}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13034649483822536, phi_a_st: 0.07163856470144095, dphi_b: -0.11243869191124888, dphi_k_st: 0.04636810653584456, dphi_k_sw: 0.10116755999810463, dphi_a_st: -0.11020889712531211, bias: -0.22018403474004972}
      inter_leg: {phi_t_st: 0.15570232462145475, phi_il: 0.05310309540117758, phi_k_st: 0.033317180301055856, phi_k_sw: -0.04031777015267461, phi_a_st: 0.02679662984889921, dphi_il: -0.24706654864297903, bias: 0.7073172147178414}
      stance_knee: {phi_k_st: -0.13149552671890974, dphi_k_st: 0.022106047566990663, bias: 0.13602173330854272}
      swing_knee: {phi_k_sw: 0.08982118941215207, dphi_k_sw: -0.01861109490797629, bias: -0.12357335844093835}
      stance_ankle: {phi_b: -0.003425991586154753, phi_k_st: -0.059871248253498655, phi_a_st: 0.16412022902012577, phi_a_sw: 0.1252282380364856, dphi_t_st: 0.01916020438148679, dphi_il: 0.05896436584291803, dphi_k_st: -0.1679562782526681, dphi_a_st: 0.014963355888794782, dphi_a_sw: 0.04492465351207754, bias: -0.4134017941873231}
      swing_ankle: {phi_a_sw: -0.05268853195484223, dphi_a_sw: 0.048240840719856105, bias: -0.03643058873773056}
      hip_adduction: {phi_a_st: 0.0750206031814557, dphi_a_st: 0.06056753831941593, phi_roll: -0.015545124822932996, phi_yaw: -0.07391861875476545, phi_add: 0.05221915457140008, dphi_roll: 0.27681035857240777, dphi_yaw: 0.04677343765792199, dphi_add: 0.059308205901902424, bias: 0.1637716728847852}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128567924168378, inter_leg: 1.1336021412282151, stance_knee: 1.011936224403842, swing_knee: 1.0533777739500834, stance_ankle: 1.0177753426182787, swing_ankle: 0.9933678881985585, hip_adduction: 0.9818475973683949}
    pd_gains:
      upper_body: {kp: 36.860340380103416, kd: 1.1110748763188558}
      inter_leg: {kp: 28.089013219195554, kd: 0.24194402376570456}
      stance_knee: {kp: 39.60726946005684, kd: 1.2913030160916787}
      swing_knee: {kp: 2.683837321990836, kd: 0.09443743124109633}
      stance_ankle: {kp: 34.442458006025944, kd: 0.45574631842663715}
      swing_ankle: {kp: 6.694818714001541, kd: 0.44742050892188967}
      hip_adduction: {kp: 15.620314515758427, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13883437159653678, phi_a_st: 0.0719426782652183, dphi_b: -0.11201616727273507, dphi_k_st: 0.07063198271454124, dphi_k_sw: 0.10538698741239862, dphi_a_st: -0.0846020169062725, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.1521647219370129, phi_il: 0.05998180265694158, phi_k_st: 0.04121342769182732, phi_k_sw: -0.04726873757987096, phi_a_st: 0.02218281029516826, dphi_il: -0.235257624100736, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.1389390152862137, dphi_k_st: 0.07263705163149031, bias: 0.11338278031552151}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.021210433771672872, bias: -0.07648081573015898}
      stance_ankle: {phi_b: -0.027531534425909814, phi_k_st: -0.07380662482869149, phi_a_st: 0.17657058895186506, phi_a_sw: 0.1465800874871076, dphi_t_st: 0.03262637944526825, dphi_il: 0.09733043661643156, dphi_k_st: -0.15276141788084052, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.03424447223567932, bias: -0.39864864447950515}
      swing_ankle: {phi_a_sw: -0.05331982898100244, dphi_a_sw: 0.033332427787467145, bias: -0.01677949741214235}
      hip_adduction: {phi_a_st: 0.06955016275816527, dphi_a_st: 0.055663798871901926, phi_roll: -0.03470309161143094, phi_yaw: -0.09645509498792605, phi_add: 0.038982541154307035, dphi_roll: 0.30153284445930817, dphi_yaw: 0.06311101089607307, dphi_add: 0.06147709543426458, bias: 0.16465159109288494}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.96670887354496, inter_leg: 1.1342633939562068, stance_knee: 1.0318022824791844, swing_knee: 1.0522954395764763, stance_ankle: 0.9606927217762775, swing_ankle: 1.0037123959678433, hip_adduction: 1.0429362342413238}
    pd_gains:
      upper_body: {kp: 36.85616633392153, kd: 1.0999289496503555}
      inter_leg: {kp: 28.064165731281637, kd: 0.26458609777278413}
      stance_knee: {kp: 39.6098760575557, kd: 1.260383246156625}
      swing_knee: {kp: 2.698153865502376, kd: 0.07375890416273055}
      stance_ankle: {kp: 34.4454902651479, kd: 0.44943753991756263}
      swing_ankle: {kp: 6.697593927882925, kd: 0.42637109800548156}
      hip_adduction: {kp: 15.584505919043123, kd: 1.1113083666636372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14277729706380785, phi_a_st: 0.094658775825443, dphi_b: -0.1247190340080371, dphi_k_st: 0.08717191260119528, dphi_k_sw: 0.11508350114475129, dphi_a_st: -0.05393442013964833, bias: -0.2160040670553148}
      inter_leg: {phi_t_st: 0.15282737797935386, phi_il: 0.08057874149579156, phi_k_st: 0.015774979856478136, phi_k_sw: -0.050064191245866, phi_a_st: 0.009311755003510105, dphi_il: -0.2534512306974426, bias: 0.7298204360026707}
      stance_knee: {phi_k_st: -0.1420196907482348, dphi_k_st: 0.07428408224019213, bias: 0.11917482104864677}
      swing_knee: {phi_k_sw: 0.09088909962153438, dphi_k_sw: -0.07275307742809227, bias: -0.08030335102719767}
      stance_ankle: {phi_b: -0.01579741794046705, phi_k_st: -0.05811374724686153, phi_a_st: 0.18296856145184998, phi_a_sw: 0.13816485784392205, dphi_t_st: 0.02563019065625746, dphi_il: 0.0679597586865104, dphi_k_st: -0.15236871098241683, dphi_a_st: -0.005769860459034375, dphi_a_sw: 0.05865253766323132, bias: -0.41179779353765367}
      swing_ankle: {phi_a_sw: -0.050173381433293, dphi_a_sw: 0.019998012714810998, bias: -0.03108931357484736}
      hip_adduction: {phi_a_st: 0.07685612239801501, dphi_a_st: 0.048572015697587574, phi_roll: -0.03713826608341986, phi_yaw: -0.09281009705360177, phi_add: 0.03235505240198009, dphi_roll: 0.29463979686515585, dphi_yaw: 0.06624456680728075, dphi_add: 0.032242533258459126, bias: 0.1676027468309421}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9265718461874216, inter_leg: 1.126729567571137, stance_knee: 1.0130292826187177, swing_knee: 1.0456322703332277, stance_ankle: 1.0182197761106901, swing_ankle: 0.9890978174696543, hip_adduction: 1.036482635733152}
    pd_gains:
      upper_body: {kp: 36.844792981874896, kd: 1.1078690665274407}
      inter_leg: {kp: 28.09104221818309, kd: 0.2775547151076884}
      stance_knee: {kp: 39.614154381021926, kd: 1.287284147500238}
      swing_knee: {kp: 2.6848276688202986, kd: 0.08924833854204205}
      stance_ankle: {kp: 34.44779278181861, kd: 0.4488788484760174}
      swing_ankle: {kp: 6.695923651554734, kd: 0.4332910770858303}
      hip_adduction: {kp: 15.621132289599904, kd: 1.0719712065960492}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12948771667453163, phi_a_st: 0.07357327094178971, dphi_b: -0.12241734899632223, dphi_k_st: 0.08013653160444949, dphi_k_sw: 0.0983609487146151, dphi_a_st: -0.0616616174244422, bias: -0.21147985593782298}
      inter_leg: {phi_t_st: 0.14130409961337576, phi_il: 0.04552112764097928, phi_k_st: 0.006177145448281989, phi_k_sw: -0.0512234481763995, phi_a_st: 0.007191474324058127, dphi_il: -0.253490498879338, bias: 0.7156403015223465}
      stance_knee: {phi_k_st: -0.1302924791667317, dphi_k_st: 0.06296581240091452, bias: 0.10993713053188099}
      swing_knee: {phi_k_sw: 0.08646904031894831, dphi_k_sw: -0.016707719427406533, bias: -0.13714013347434045}
      stance_ankle: {phi_b: -0.0004237894785139905, phi_k_st: -0.050200675495079006, phi_a_st: 0.1833678191281819, phi_a_sw: 0.1489405612436165, dphi_t_st: 0.015618726402077517, dphi_il: 0.1027290531842269, dphi_k_st: -0.19036105795750913, dphi_a_st: -0.0018033717401208845, dphi_a_sw: 0.03529655301221679, bias: -0.39745259068923655}
      swing_ankle: {phi_a_sw: -0.04727102938726793, dphi_a_sw: 0.021602145561509793, bias: -0.013364138695636947}
      hip_adduction: {phi_a_st: 0.07060367187470218, dphi_a_st: 0.04705986667309768, phi_roll: -0.035341246640906404, phi_yaw: -0.09786306849926096, phi_add: 0.04741362499042126, dphi_roll: 0.2902738781029214, dphi_yaw: 0.05928347253852719, dphi_add: 0.05694367806260505, bias: 0.16787261248451996}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9116558015059214, inter_leg: 1.1420270486584776, stance_knee: 0.973153595053728, swing_knee: 1.0348392391051324, stance_ankle: 0.987902354268572, swing_ankle: 0.9423297822396223, hip_adduction: 1.015102941630674}
    pd_gains:
      upper_body: {kp: 36.82664580112641, kd: 1.0961683604792838}
      inter_leg: {kp: 28.074151766491052, kd: 0.24600304719818256}
      stance_knee: {kp: 39.59433333298882, kd: 1.2729272077332028}
      swing_knee: {kp: 2.691250595168026, kd: 0.055616678586750755}
      stance_ankle: {kp: 34.42943834144339, kd: 0.4501367404410401}
      swing_ankle: {kp: 6.661001245981022, kd: 0.4376352971173482}
      hip_adduction: {kp: 15.619880735754409, kd: 1.0916520635229214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1298258951577469, phi_a_st: 0.061027982873437525, dphi_b: -0.12086783894117173, dphi_k_st: 0.06038606535109498, dphi_k_sw: 0.09023814563894875, dphi_a_st: -0.060799614939896184, bias: -0.2214894645726849}
      inter_leg: {phi_t_st: 0.14255639644350734, phi_il: 0.06923458715072757, phi_k_st: 0.024563244082949152, phi_k_sw: -0.08314290963642884, phi_a_st: 0.023876369253097014, dphi_il: -0.2537477092126722, bias: 0.7338356260108145}
      stance_knee: {phi_k_st: -0.11006574385758784, dphi_k_st: 0.0331475239160677, bias: 0.11358510665464268}
      swing_knee: {phi_k_sw: 0.101444759323312, dphi_k_sw: -0.05760744183885138, bias: -0.08703155241863615}
      stance_ankle: {phi_b: -0.015104652415036533, phi_k_st: -0.05890035285128743, phi_a_st: 0.1542437912141319, phi_a_sw: 0.14548062592745387, dphi_t_st: 0.04695023394861869, dphi_il: 0.08289071144578206, dphi_k_st: -0.15523143613060192, dphi_a_st: -0.022014466090636932, dphi_a_sw: 0.04332935973661639, bias: -0.4041555339738447}
      swing_ankle: {phi_a_sw: -0.045787897447818415, dphi_a_sw: 0.06398894676033151, bias: -0.010759929192842823}
      hip_adduction: {phi_a_st: 0.07930930276954981, dphi_a_st: 0.0542968512456616, phi_roll: -0.012693096473741311, phi_yaw: -0.06828835165215709, phi_add: 0.11921324746281761, dphi_roll: 0.3051692945771681, dphi_yaw: 0.05416856355106644, dphi_add: 0.06863489704827468, bias: 0.16980949173437274}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928848305285183, inter_leg: 1.136633637904404, stance_knee: 1.0108212023345429, swing_knee: 1.0559840428628275, stance_ankle: 1.0066432266667171, swing_ankle: 0.9667818789309818, hip_adduction: 1.0085467949458848}
    pd_gains:
      upper_body: {kp: 36.843202766821776, kd: 1.1005606657115592}
      inter_leg: {kp: 28.09230853319011, kd: 0.2601273000138993}
      stance_knee: {kp: 39.66035591055358, kd: 1.2694605211451817}
      swing_knee: {kp: 2.6733644430324577, kd: 0.07681101799090284}
      stance_ankle: {kp: 34.38971154839042, kd: 0.42452830101972444}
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
      upper_body: {phi_b: 0.1454273002814688, phi_a_st: 0.08227563928728504, dphi_b: -0.14172660544974164, dphi_k_st: 0.06826274875952786, dphi_k_sw: 0.08682379665032032, dphi_a_st: -0.05711908527027324, bias: -0.23781625072022172}
      inter_leg: {phi_t_st: 0.14490676825068652, phi_il: 0.0829339433646486, phi_k_st: 0.03438022318289609, phi_k_sw: -0.06867352254464848, phi_a_st: 0.02059804959462076, dphi_il: -0.247665351731796, bias: 0.7340094711533046}
      stance_knee: {phi_k_st: -0.13125100066808335, dphi_k_st: 0.028016469484106802, bias: 0.11102370637713883}
      swing_knee: {phi_k_sw: 0.0782903213591943, dphi_k_sw: -0.04639745754081755, bias: -0.13218565233669843}
      stance_ankle: {phi_b: -0.03626014445018172, phi_k_st: -0.04902097076308595, phi_a_st: 0.1572422498327972, phi_a_sw: 0.1322227000598431, dphi_t_st: 0.03535580886026352, dphi_il: 0.05640851602439276, dphi_k_st: -0.12089622974706171, dphi_a_st: -0.009322933172127661, dphi_a_sw: 0.03760027579630874, bias: -0.41890804046258484}
      swing_ankle: {phi_a_sw: -0.037335147702756456, dphi_a_sw: 0.033577824944639484, bias: -0.026096954957526508}
      hip_adduction: {phi_a_st: 0.06139150734424192, dphi_a_st: 0.03278354912566816, phi_roll: -0.02880616993789459, phi_yaw: -0.0860310066285622, phi_add: 0.10529731060608494, dphi_roll: 0.2516043648366157, dphi_yaw: 0.057173569256229274, dphi_add: 0.05757318902481762, bias: 0.17589288314691762}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9009333304174296, inter_leg: 1.1245178414014505, stance_knee: 1.0023774365109843, swing_knee: 1.0379067889449909, stance_ankle: 1.0024195590899887, swing_ankle: 0.9917896665969279, hip_adduction: 1.0068661969945008}
    pd_gains:
      upper_body: {kp: 36.828781042542026, kd: 1.0871881522894846}
      inter_leg: {kp: 28.083079184840997, kd: 0.25379797068636734}
      stance_knee: {kp: 39.6344345384216, kd: 1.301376932140461}
      swing_knee: {kp: 2.6852948283457647, kd: 0.06950480004090658}
      stance_ankle: {kp: 34.38595586048499, kd: 0.4354121511497113}
      swing_ankle: {kp: 6.688092472485427, kd: 0.4200857997519297}
      hip_adduction: {kp: 15.551934199574172, kd: 1.1086975015967353}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1278010607449994, phi_a_st: 0.0908921047906557, dphi_b: -0.15096723235560056, dphi_k_st: 0.05936916880001465, dphi_k_sw: 0.11364914809717974, dphi_a_st: -0.08442969985557736, bias: -0.2186712233151403}
      inter_leg: {phi_t_st: 0.1731352052868285, phi_il: 0.055815639850011416, phi_k_st: 0.03392276432524388, phi_k_sw: -0.07033609283836137, phi_a_st: 0.012002459337910481, dphi_il: -0.2401597923247152, bias: 0.7255243440616548}
      stance_knee: {phi_k_st: -0.10766890866708628, dphi_k_st: 0.07319756855859341, bias: 0.11538489103427102}
      swing_knee: {phi_k_sw: 0.10826323942263218, dphi_k_sw: -0.04718294145493542, bias: -0.10079125060188507}
      stance_ankle: {phi_b: -0.011270776563737137, phi_k_st: -0.05446976532328419, phi_a_st: 0.16775233398710454, phi_a_sw: 0.12469436005000974, dphi_t_st: 0.062485979574684665, dphi_il: 0.06619167059703433, dphi_k_st: -0.1568208530749972, dphi_a_st: 0.005445872262126186, dphi_a_sw: 0.04339467231632095, bias: -0.3991033309234535}
      swing_ankle: {phi_a_sw: -0.06999782757808592, dphi_a_sw: 0.05999752596103871, bias: -0.023301005823665046}
      hip_adduction: {phi_a_st: 0.06140218987126917, dphi_a_st: 0.03520465687500878, phi_roll: -0.010603393263148861, phi_yaw: -0.0839130453199428, phi_add: 0.11729180834969985, dphi_roll: 0.31295609153559806, dphi_yaw: 0.07686766336583715, dphi_add: 0.044382021984545904, bias: 0.16065229768367922}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396876674655583, inter_leg: 1.1464426577394184, stance_knee: 1.0321246099559294, swing_knee: 1.0698638125689615, stance_ankle: 1.0177753426182787, swing_ankle: 0.9955464321575326, hip_adduction: 0.9949804182004681}
    pd_gains:
      upper_body: {kp: 36.84908018116064, kd: 1.093774005538041}
      inter_leg: {kp: 28.014615698374822, kd: 0.24171022979305665}
      stance_knee: {kp: 39.60929627694562, kd: 1.2832084967567912}
      swing_knee: {kp: 2.683837321990836, kd: 0.07608995986224537}
      stance_ankle: {kp: 34.43017414448465, kd: 0.44740957433522555}
      swing_ankle: {kp: 6.655386268313722, kd: 0.4460576657039028}
      hip_adduction: {kp: 15.567642374262597, kd: 1.1026280393435732}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13825617658572967, phi_a_st: 0.07228632803139164, dphi_b: -0.15580662007056484, dphi_k_st: 0.04944199788836265, dphi_k_sw: 0.10275480793725113, dphi_a_st: -0.09702548184006551, bias: -0.2160070997065468}
      inter_leg: {phi_t_st: 0.13108494576263469, phi_il: 0.0586388005829532, phi_k_st: 0.010963860555329084, phi_k_sw: -0.04061684487526865, phi_a_st: 0.02218281029516826, dphi_il: -0.25784921774019304, bias: 0.7295852928956391}
      stance_knee: {phi_k_st: -0.13558402810265147, dphi_k_st: 0.026496834556219172, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.09250947800633046, dphi_k_sw: -0.016961213111797758, bias: -0.08677476470191635}
      stance_ankle: {phi_b: -0.018702475221701348, phi_k_st: -0.06270478680685487, phi_a_st: 0.17657058895186506, phi_a_sw: 0.12350138042116852, dphi_t_st: 0.039173160819920456, dphi_il: 0.05761946129225658, dphi_k_st: -0.15276141788084052, dphi_a_st: 0.020189235155084775, dphi_a_sw: 0.040741925911637174, bias: -0.3984353084363736}
      swing_ankle: {phi_a_sw: -0.05331982898100244, dphi_a_sw: 0.04621240866294045, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.06189494030412914, dphi_a_st: 0.039665855145531934, phi_roll: -0.021173188142045787, phi_yaw: -0.09645509498792605, phi_add: 0.09432794009120289, dphi_roll: 0.30153284445930817, dphi_yaw: 0.038700182265437796, dphi_add: 0.06601445585869561, bias: 0.1402293326250492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9299596058878599, inter_leg: 1.135125374823142, stance_knee: 1.0139212346003132, swing_knee: 1.020774136533061, stance_ankle: 1.001046503845633, swing_ankle: 0.966863324342706, hip_adduction: 1.0041130111675325}
    pd_gains:
      upper_body: {kp: 36.8337257883066, kd: 1.103017750284519}
      inter_leg: {kp: 28.088082246800813, kd: 0.2581862008160295}
      stance_knee: {kp: 39.59673242670902, kd: 1.2605978338469044}
      swing_knee: {kp: 2.676453483855441, kd: 0.07850638674310187}
      stance_ankle: {kp: 34.391621449234265, kd: 0.4161026963714861}
      swing_ankle: {kp: 6.680208148715936, kd: 0.4435717043617046}
      hip_adduction: {kp: 15.568175633356365, kd: 1.0694473728552432}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13237416211247383, phi_a_st: 0.08684968166328486, dphi_b: -0.15237168954056082, dphi_k_st: 0.07105200342774641, dphi_k_sw: 0.08650394899821194, dphi_a_st: -0.04469873561856545, bias: -0.2580103183768499}
      inter_leg: {phi_t_st: 0.1391939997637938, phi_il: 0.08951224210686415, phi_k_st: 0.03167555032170417, phi_k_sw: -0.0821416488832528, phi_a_st: 0.01663542874420503, dphi_il: -0.28375297564728996, bias: 0.7351858529803408}
      stance_knee: {phi_k_st: -0.1298568209804526, dphi_k_st: 0.0823144387938471, bias: 0.11601113845444311}
      swing_knee: {phi_k_sw: 0.08844268216712929, dphi_k_sw: -0.041593102112220254, bias: -0.12600135881872002}
      stance_ankle: {phi_b: -0.04413810243918382, phi_k_st: -0.03263209502527406, phi_a_st: 0.152581207566028, phi_a_sw: 0.12190919882528914, dphi_t_st: 0.03232193008532887, dphi_il: 0.05532929991998162, dphi_k_st: -0.17498614030718376, dphi_a_st: -0.010853831398147204, dphi_a_sw: 0.04694876248102401, bias: -0.42089677302648476}
      swing_ankle: {phi_a_sw: -0.048384839896350916, dphi_a_sw: 0.0408368741176964, bias: -0.022985961583716265}
      hip_adduction: {phi_a_st: 0.06257346530335398, dphi_a_st: 0.02546830441372907, phi_roll: -0.02926059486293328, phi_yaw: -0.0852175331791033, phi_add: 0.11053287794651577, dphi_roll: 0.28455660713882275, dphi_yaw: 0.0615770945620188, dphi_add: 0.04736751114137531, bias: 0.1730771238972535}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.928848305285183, inter_leg: 1.136633637904404, stance_knee: 0.9990196255443501, swing_knee: 1.0730113986948728, stance_ankle: 0.9771090511852972, swing_ankle: 0.9760521325733268, hip_adduction: 1.0049517842467586}
    pd_gains:
      upper_body: {kp: 36.843202766821776, kd: 1.1000272453112767}
      inter_leg: {kp: 28.09230853319011, kd: 0.31260448689467374}
      stance_knee: {kp: 39.59272804603542, kd: 1.2729002083108507}
      swing_knee: {kp: 2.6733644430324577, kd: 0.08530618631214618}
      stance_ankle: {kp: 34.38971154839042, kd: 0.42452830101972444}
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
      upper_body: {phi_b: 0.15402112371755658, phi_a_st: 0.08227563928728504, dphi_b: -0.14172660544974164, dphi_k_st: 0.06826274875952786, dphi_k_sw: 0.08398284499004921, dphi_a_st: -0.052351435996414945, bias: -0.24190713511882053}
      inter_leg: {phi_t_st: 0.14486833100223281, phi_il: 0.08637919704942772, phi_k_st: 0.03438022318289609, phi_k_sw: -0.07272094985226032, phi_a_st: 0.03143856328385624, dphi_il: -0.26554195574241996, bias: 0.7338659433936217}
      stance_knee: {phi_k_st: -0.13125100066808335, dphi_k_st: 0.032099336810203535, bias: 0.11589300459766329}
      swing_knee: {phi_k_sw: 0.0782903213591943, dphi_k_sw: -0.04844874060170676, bias: -0.11270330723035406}
      stance_ankle: {phi_b: -0.039840534973868524, phi_k_st: -0.06267790564657043, phi_a_st: 0.17685164901650594, phi_a_sw: 0.1457444138469991, dphi_t_st: 0.040239218379000324, dphi_il: 0.05829594041100388, dphi_k_st: -0.16597060908617076, dphi_a_st: -0.009322933172127661, dphi_a_sw: 0.03203188639092096, bias: -0.4042321030072859}
      swing_ankle: {phi_a_sw: -0.03790704694488393, dphi_a_sw: 0.0401340076079372, bias: -0.00785164044780429}
      hip_adduction: {phi_a_st: 0.062078232183542914, dphi_a_st: 0.03303915384704659, phi_roll: -0.02880616993789459, phi_yaw: -0.08343712302379923, phi_add: 0.1013173906827432, dphi_roll: 0.2737119278733224, dphi_yaw: 0.06771841587401171, dphi_add: 0.04611376616579725, bias: 0.18635084089634985}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9490623991814309, inter_leg: 1.0992273871856075, stance_knee: 1.0036208591776064, swing_knee: 1.0598218394797774, stance_ankle: 1.0100275173990336, swing_ankle: 0.9816302266413589, hip_adduction: 1.0126746678512173}
    pd_gains:
      upper_body: {kp: 36.84013213903809, kd: 1.0833188376641805}
      inter_leg: {kp: 28.07047231378779, kd: 0.2418041972302579}
      stance_knee: {kp: 39.637079972022725, kd: 1.2918955521276219}
      swing_knee: {kp: 2.698427014225638, kd: 0.07163245463653617}
      stance_ankle: {kp: 34.393084748790635, kd: 0.46467205744860496}
      swing_ankle: {kp: 6.673382514324057, kd: 0.41690050328869843}
      hip_adduction: {kp: 15.563171180418312, kd: 1.1018566225839481}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.1635505556245726, phi_a_st: 0.08428723394565459, dphi_b: -0.1538484015669767, dphi_k_st: 0.06758829854908041, dphi_k_sw: 0.1063892309866674, dphi_a_st: -0.09369671109022815, bias: -0.2217545416516451}
      inter_leg: {phi_t_st: 0.1690414282425496, phi_il: 0.056838616680545885, phi_k_st: 0.02883945791554803, phi_k_sw: -0.06896960268956306, phi_a_st: 0.026818795037178364, dphi_il: -0.24351919783479828, bias: 0.7300797703123022}
      stance_knee: {phi_k_st: -0.1282821447587687, dphi_k_st: 0.07361661245650368, bias: 0.13360033025120568}
      swing_knee: {phi_k_sw: 0.08622678913939562, dphi_k_sw: -0.006436053837179361, bias: -0.08904213398265196}
      stance_ankle: {phi_b: -0.017208971304687768, phi_k_st: -0.05914398747111621, phi_a_st: 0.1664923462802016, phi_a_sw: 0.12030614636248768, dphi_t_st: 0.023564572831049003, dphi_il: 0.05882091305710232, dphi_k_st: -0.17538532760180978, dphi_a_st: -0.007762417931336982, dphi_a_sw: 0.049068966096913066, bias: -0.40754046439962655}
      swing_ankle: {phi_a_sw: -0.0561066449009347, dphi_a_sw: 0.03301203738224594, bias: -0.05222931074213936}
      hip_adduction: {phi_a_st: 0.08030191117337036, dphi_a_st: 0.07032456116469103, phi_roll: 0.0038256432095799893, phi_yaw: -0.09549403905709179, phi_add: 0.10965601601560923, dphi_roll: 0.3141749049190054, dphi_yaw: 0.08213621757364667, dphi_add: 0.05490367170116574, bias: 0.15876080033258919}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396876674655583, inter_leg: 1.157546745565172, stance_knee: 0.999711869830698, swing_knee: 1.0698638125689615, stance_ankle: 1.018904486279435, swing_ankle: 0.9776879651030728, hip_adduction: 1.0399080465233979}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.093774005538041}
      inter_leg: {kp: 28.014615698374822, kd: 0.2737482271157162}
      stance_knee: {kp: 39.64543868123469, kd: 1.2747213076533297}
      swing_knee: {kp: 2.671306230590047, kd: 0.08664118651900128}
      stance_ankle: {kp: 34.44133843564594, kd: 0.45114965461788425}
      swing_ankle: {kp: 6.7003901179384, kd: 0.43623538852430493}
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
      upper_body: {phi_b: 0.13157553472916128, phi_a_st: 0.0877682717968584, dphi_b: -0.15580662007056484, dphi_k_st: 0.05248838543266782, dphi_k_sw: 0.10275480793725113, dphi_a_st: -0.07542636491231143, bias: -0.24164742431922975}
      inter_leg: {phi_t_st: 0.12840123772781467, phi_il: 0.05399359151683373, phi_k_st: 0.014883379474080565, phi_k_sw: -0.052559538419461024, phi_a_st: 0.03393021994989777, dphi_il: -0.25784921774019304, bias: 0.7295852928956391}
      stance_knee: {phi_k_st: -0.12958150151682532, dphi_k_st: 0.026496834556219172, bias: 0.11093057700629558}
      swing_knee: {phi_k_sw: 0.08993107718555496, dphi_k_sw: -0.07453452725802313, bias: -0.13489133270356884}
      stance_ankle: {phi_b: -0.018702475221701348, phi_k_st: -0.06270478680685487, phi_a_st: 0.1591322620474556, phi_a_sw: 0.14549788223577306, dphi_t_st: 0.039173160819920456, dphi_il: 0.05761946129225658, dphi_k_st: -0.16092468833617118, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.059940192977495234, bias: -0.40167865061934094}
      swing_ankle: {phi_a_sw: -0.05305046926987483, dphi_a_sw: 0.0291547907788878, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.06189494030412914, dphi_a_st: 0.039665855145531934, phi_roll: -0.0374281148429611, phi_yaw: -0.08570534104573888, phi_add: 0.03767508315455115, dphi_roll: 0.26284634730568407, dphi_yaw: 0.05507384177411035, dphi_add: 0.06601445585869561, bias: 0.16358062270562485}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9313134838764682, inter_leg: 1.1426242213951048, stance_knee: 1.0084971959686901, swing_knee: 1.0710462236414178, stance_ankle: 0.959149830025687, swing_ankle: 0.9873292366718532, hip_adduction: 0.9910411132549759}
    pd_gains:
      upper_body: {kp: 36.863606299823545, kd: 1.0780527687496473}
      inter_leg: {kp: 28.085493889748044, kd: 0.22711626747849165}
      stance_knee: {kp: 39.64443204097942, kd: 1.3048880718208529}
      swing_knee: {kp: 2.6735904882766897, kd: 0.07795988155456168}
      stance_ankle: {kp: 34.439470423245346, kd: 0.4499554330987206}
      swing_ankle: {kp: 6.685430950886054, kd: 0.44638761732301585}
      hip_adduction: {kp: 15.608934450904759, kd: 1.1114538792336155}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14844714150568114, phi_a_st: 0.07096647073853593, dphi_b: -0.12270490190447261, dphi_k_st: 0.07106850771316801, dphi_k_sw: 0.0967694717601918, dphi_a_st: -0.09486935498515114, bias: -0.24337600932665487}
      inter_leg: {phi_t_st: 0.15160778226992982, phi_il: 0.06228926456415301, phi_k_st: 0.0416352718250084, phi_k_sw: -0.05801712521893133, phi_a_st: 0.013926572983670407, dphi_il: -0.24785518214746322, bias: 0.7397983625519096}
      stance_knee: {phi_k_st: -0.13100574233427523, dphi_k_st: 0.020408711543255034, bias: 0.13771186735114427}
      swing_knee: {phi_k_sw: 0.10588116697831973, dphi_k_sw: -0.010010133756435158, bias: -0.09371795422291411}
      stance_ankle: {phi_b: -0.012511653006845001, phi_k_st: -0.08017291145864941, phi_a_st: 0.17990968380468703, phi_a_sw: 0.14804680526043423, dphi_t_st: 0.037703703210430144, dphi_il: 0.0643595182910165, dphi_k_st: -0.18531892925454538, dphi_a_st: -0.008606465905670407, dphi_a_sw: 0.05328506838801928, bias: -0.4073595032491413}
      swing_ankle: {phi_a_sw: -0.11493351139732057, dphi_a_sw: 0.020024776412490338, bias: -0.041349992815315186}
      hip_adduction: {phi_a_st: 0.07441271413586746, dphi_a_st: 0.044440830400097366, phi_roll: -0.0042355637640058875, phi_yaw: -0.09391793200861825, phi_add: 0.06905487279950806, dphi_roll: 0.31973427819188655, dphi_yaw: 0.06530137572084324, dphi_add: 0.05199953187249848, bias: 0.14844416201801405}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9358759486932341, inter_leg: 1.1387287554264933, stance_knee: 1.0178821296450846, swing_knee: 1.0507552694445679, stance_ankle: 0.9980959092171257, swing_ankle: 0.9771822716219444, hip_adduction: 0.9984389397184579}
    pd_gains:
      upper_body: {kp: 36.86406578751142, kd: 1.103014311540067}
      inter_leg: {kp: 28.10270865608984, kd: 0.2544094631924241}
      stance_knee: {kp: 39.60319211593713, kd: 1.2890457651893499}
      swing_knee: {kp: 2.6963084269535242, kd: 0.0646284257886256}
      stance_ankle: {kp: 34.41765543448259, kd: 0.4482790067802145}
      swing_ankle: {kp: 6.693828035494127, kd: 0.4583027374993662}
      hip_adduction: {kp: 15.612978278759353, kd: 1.0877575562463027}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13347943003366006, phi_a_st: 0.07144056037477575, dphi_b: -0.11352785033880926, dphi_k_st: 0.06176684523436212, dphi_k_sw: 0.0936979653265756, dphi_a_st: -0.0700733797688661, bias: -0.2274886427761874}
      inter_leg: {phi_t_st: 0.1344687476310773, phi_il: 0.05939514159049158, phi_k_st: 0.042837093567539786, phi_k_sw: -0.044565947680190225, phi_a_st: 0.00978934353065953, dphi_il: -0.2536645242623402, bias: 0.703283416157084}
      stance_knee: {phi_k_st: -0.10130240676376064, dphi_k_st: 0.0212691191258097, bias: 0.1301528653903492}
      swing_knee: {phi_k_sw: 0.10471511497160957, dphi_k_sw: -0.06251846155871665, bias: -0.07803247899373848}
      stance_ankle: {phi_b: -0.014148399956926768, phi_k_st: -0.027372009130378152, phi_a_st: 0.14138927614210803, phi_a_sw: 0.14655512186816505, dphi_t_st: 0.04257670630471235, dphi_il: 0.08950512370662536, dphi_k_st: -0.1786763409996826, dphi_a_st: -0.017162979075747833, dphi_a_sw: 0.05590416501117688, bias: -0.4115798021885824}
      swing_ankle: {phi_a_sw: -0.04465539462008212, dphi_a_sw: 0.07442565894723682, bias: -0.04823943165559759}
      hip_adduction: {phi_a_st: 0.07544334782374632, dphi_a_st: 0.037746506445271395, phi_roll: -0.036083328044476774, phi_yaw: -0.09221623913863257, phi_add: 0.09551552197772589, dphi_roll: 0.2792119863334183, dphi_yaw: 0.07729933430123424, dphi_add: 0.061614002713264254, bias: 0.16556273782989878}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9263314468899632, inter_leg: 1.1539795936902693, stance_knee: 0.9900850563043927, swing_knee: 1.058970210321813, stance_ankle: 0.9819194061672054, swing_ankle: 0.9727557809591976, hip_adduction: 0.9979226568693796}
    pd_gains:
      upper_body: {kp: 36.842631802736335, kd: 1.09273974990261}
      inter_leg: {kp: 28.084478205635936, kd: 0.24975978025813667}
      stance_knee: {kp: 39.60828478391353, kd: 1.258599294913409}
      swing_knee: {kp: 2.682164662855655, kd: 0.07779239845945707}
      stance_ankle: {kp: 34.4555052603884, kd: 0.4265555309829801}
      swing_ankle: {kp: 6.677316457014872, kd: 0.42394277903605815}
      hip_adduction: {kp: 15.560047960938212, kd: 1.0618703726098684}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12101212854367673, phi_a_st: 0.07712545578325818, dphi_b: -0.12734619939767391, dphi_k_st: 0.07516653586648325, dphi_k_sw: 0.08430227877038689, dphi_a_st: -0.0734373592625718, bias: -0.2516409733296386}
      inter_leg: {phi_t_st: 0.13965340913629817, phi_il: 0.06685138118842679, phi_k_st: 0.018330046915042995, phi_k_sw: -0.060752622303851075, phi_a_st: 0.02801084647337301, dphi_il: -0.2720057783711649, bias: 0.7160121652152159}
      stance_knee: {phi_k_st: -0.1193110455858762, dphi_k_st: 0.009747005141507316, bias: 0.09428577794899519}
      swing_knee: {phi_k_sw: 0.07071239899409491, dphi_k_sw: -0.07740639269714897, bias: -0.12325459773623385}
      stance_ankle: {phi_b: -0.025378982504567032, phi_k_st: -0.06492858472499688, phi_a_st: 0.15998052247524533, phi_a_sw: 0.11636619796072876, dphi_t_st: 0.040552492938702785, dphi_il: 0.07765603093433278, dphi_k_st: -0.17045279127384508, dphi_a_st: -0.023136985797348908, dphi_a_sw: 0.03340822928765667, bias: -0.40240378783506975}
      swing_ankle: {phi_a_sw: -0.047635876099376785, dphi_a_sw: 0.024589724624116883, bias: -0.018002979228756433}
      hip_adduction: {phi_a_st: 0.07421631733691135, dphi_a_st: 0.0814457180581662, phi_roll: -0.010740641541782307, phi_yaw: -0.08039139566027823, phi_add: 0.09834335319124476, dphi_roll: 0.3032986277732201, dphi_yaw: 0.0705674887028592, dphi_add: 0.047339577714849215, bias: 0.1880982321822956}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9128516087508793, inter_leg: 1.1471847346555817, stance_knee: 0.995471960760035, swing_knee: 1.0252363163895029, stance_ankle: 1.0250408486354596, swing_ankle: 0.9833241742055485, hip_adduction: 1.0061045689679675}
    pd_gains:
      upper_body: {kp: 36.8609795971291, kd: 1.1021462062227345}
      inter_leg: {kp: 28.028410769865086, kd: 0.2783005102563824}
      stance_knee: {kp: 39.59292442248865, kd: 1.262364928104171}
      swing_knee: {kp: 2.6618567451294934, kd: 0.0810793683533307}
      stance_ankle: {kp: 34.433358395204564, kd: 0.45691412092889144}
      swing_ankle: {kp: 6.674140623045752, kd: 0.4331495173532195}
      hip_adduction: {kp: 15.571641318011695, kd: 1.0794721118296957}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13584597190338477, phi_a_st: 0.07351516325619417, dphi_b: -0.12229131865169778, dphi_k_st: 0.05491674981725994, dphi_k_sw: 0.10448515337839911, dphi_a_st: -0.06337803553505263, bias: -0.21228230000332662}
      inter_leg: {phi_t_st: 0.15675585302302586, phi_il: 0.06468324397265346, phi_k_st: 0.0020312684863640807, phi_k_sw: -0.0460249402714505, phi_a_st: 0.004554937248000806, dphi_il: -0.22923850973497756, bias: 0.7244689493869679}
      stance_knee: {phi_k_st: -0.12981921033774532, dphi_k_st: 0.027451702776924845, bias: 0.10625102619339823}
      swing_knee: {phi_k_sw: 0.09325935551312409, dphi_k_sw: -0.006621438456288167, bias: -0.13468488830906894}
      stance_ankle: {phi_b: 0.0038547632768245474, phi_k_st: -0.06563684466949372, phi_a_st: 0.18231730602285073, phi_a_sw: 0.12400829516576928, dphi_t_st: 0.026405044138318123, dphi_il: 0.05872798483844058, dphi_k_st: -0.15619429647959115, dphi_a_st: 0.007714436451620964, dphi_a_sw: 0.0368959971697168, bias: -0.406447122932295}
      swing_ankle: {phi_a_sw: -0.0522349843274395, dphi_a_sw: 0.03370548856672282, bias: -0.032037878488796835}
      hip_adduction: {phi_a_st: 0.06691451506878444, dphi_a_st: 0.04414895911931107, phi_roll: -0.01690584454597384, phi_yaw: -0.09495213549755104, phi_add: 0.035489872097494726, dphi_roll: 0.2985177867166025, dphi_yaw: 0.050768231097109436, dphi_add: 0.05744391576957409, bias: 0.16203173076083532}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9388052544702535, inter_leg: 1.1535515858975682, stance_knee: 0.9922858218369547, swing_knee: 1.0204436959557042, stance_ankle: 1.004592964198678, swing_ankle: 0.9916427270935901, hip_adduction: 1.068916357381816}
    pd_gains:
      upper_body: {kp: 36.86290020072508, kd: 1.0978299483859535}
      inter_leg: {kp: 28.07396350632688, kd: 0.24908121814368214}
      stance_knee: {kp: 39.586834681026524, kd: 1.2865939612103248}
      swing_knee: {kp: 2.6850181377655096, kd: 0.08913558242731932}
      stance_ankle: {kp: 34.39544413695871, kd: 0.4154528943501968}
      swing_ankle: {kp: 6.6814358883712455, kd: 0.4499735501553847}
      hip_adduction: {kp: 15.59225764991725, kd: 1.070066714065695}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13048503965794206, phi_a_st: 0.06981756521714388, dphi_b: -0.14366108641429054, dphi_k_st: 0.06341420066637006, dphi_k_sw: 0.09587623467450868, dphi_a_st: -0.07456181150893405, bias: -0.2198650706116325}
      inter_leg: {phi_t_st: 0.16303164597754094, phi_il: 0.07653602647832457, phi_k_st: 0.019827094951256334, phi_k_sw: -0.07138256348093867, phi_a_st: 0.037433786849049085, dphi_il: -0.2804522796677433, bias: 0.7073166782666013}
      stance_knee: {phi_k_st: -0.15207947211176498, dphi_k_st: 0.06920840434480871, bias: 0.10869312995814598}
      swing_knee: {phi_k_sw: 0.09343073868982085, dphi_k_sw: -0.05299804332766846, bias: -0.12083055915654457}
      stance_ankle: {phi_b: -0.028009416742004564, phi_k_st: -0.06945085318489523, phi_a_st: 0.15983481988964932, phi_a_sw: 0.11064809166208874, dphi_t_st: 0.048968859781685914, dphi_il: 0.08604073250123281, dphi_k_st: -0.18924586043845054, dphi_a_st: -0.0019124914503575387, dphi_a_sw: 0.06287506558772439, bias: -0.41668648579094664}
      swing_ankle: {phi_a_sw: -0.10284251113455643, dphi_a_sw: 0.06467709048044507, bias: -0.022134132681100982}
      hip_adduction: {phi_a_st: 0.07702796342090847, dphi_a_st: 0.03811270868228149, phi_roll: -0.022253791057250047, phi_yaw: -0.07872287383456837, phi_add: 0.10393202743230215, dphi_roll: 0.328891431282114, dphi_yaw: 0.0671763418330229, dphi_add: 0.06179400154605907, bias: 0.15847269506688258}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9397636382930904, inter_leg: 1.1557853637547637, stance_knee: 0.9990196255443501, swing_knee: 1.0283261896403775, stance_ankle: 1.0141374002945216, swing_ankle: 0.9760521325733268, hip_adduction: 0.9997144632850069}
    pd_gains:
      upper_body: {kp: 36.85703270892507, kd: 1.1000272453112767}
      inter_leg: {kp: 28.020161849996114, kd: 0.31260448689467374}
      stance_knee: {kp: 39.65434394523133, kd: 1.2729002083108507}
      swing_knee: {kp: 2.6748296209109728, kd: 0.07326378908375955}
      stance_ankle: {kp: 34.437931903888646, kd: 0.4504731366724162}
      swing_ankle: {kp: 6.674207482988135, kd: 0.4148359020343668}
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
      upper_body: {phi_b: 0.13557523498228885, phi_a_st: 0.07560079685786386, dphi_b: -0.15390712160057646, dphi_k_st: 0.05088750312204803, dphi_k_sw: 0.08398284499004921, dphi_a_st: -0.09702548184006551, bias: -0.21777360004231336}
      inter_leg: {phi_t_st: 0.13728917981708091, phi_il: 0.08637919704942772, phi_k_st: 0.03464034277837244, phi_k_sw: -0.07272094985226032, phi_a_st: 0.03143856328385624, dphi_il: -0.26554195574241996, bias: 0.7089498530296362}
      stance_knee: {phi_k_st: -0.13587091660469194, dphi_k_st: 0.032099336810203535, bias: 0.09004713911918813}
      swing_knee: {phi_k_sw: 0.09359334917774954, dphi_k_sw: -0.04844874060170676, bias: -0.12791810526081981}
      stance_ankle: {phi_b: -0.02263379633478637, phi_k_st: -0.05898895628318631, phi_a_st: 0.17685164901650594, phi_a_sw: 0.1457444138469991, dphi_t_st: 0.024536503007935032, dphi_il: 0.07323395632572473, dphi_k_st: -0.16010433130884122, dphi_a_st: -0.019662601580169865, dphi_a_sw: 0.03203188639092096, bias: -0.4042321030072859}
      swing_ankle: {phi_a_sw: -0.05422461197832516, dphi_a_sw: 0.050384563136699284, bias: -0.033532635869167576}
      hip_adduction: {phi_a_st: 0.062078232183542914, dphi_a_st: 0.03914679460872351, phi_roll: -0.013178382253403606, phi_yaw: -0.07180293662422144, phi_add: 0.1013173906827432, dphi_roll: 0.2728570519121487, dphi_yaw: 0.053335507020140734, dphi_add: 0.04451548362813578, bias: 0.1651732416329889}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9518056316767359, inter_leg: 1.133426232822084, stance_knee: 1.0041899987534049, swing_knee: 1.0593581608588087, stance_ankle: 0.9555246877271751, swing_ankle: 0.9733077452840564, hip_adduction: 1.019504368903204}
    pd_gains:
      upper_body: {kp: 36.84282186549761, kd: 1.0953119164460738}
      inter_leg: {kp: 28.024802425012773, kd: 0.2507572411871436}
      stance_knee: {kp: 39.642465080557486, kd: 1.2809077346387987}
      swing_knee: {kp: 2.670013474061657, kd: 0.0669957202984249}
      stance_ankle: {kp: 34.4325356908166, kd: 0.4292097324150088}
      swing_ankle: {kp: 6.676216950353366, kd: 0.4420909763335737}
      hip_adduction: {kp: 15.634357466893855, kd: 1.0938331992946446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13114902061390005, phi_a_st: 0.05797588006716275, dphi_b: -0.12289145101870558, dphi_k_st: 0.06882353827571315, dphi_k_sw: 0.11278736323501366, dphi_a_st: -0.09153252164770967, bias: -0.2329796760904041}
      inter_leg: {phi_t_st: 0.15303775595237448, phi_il: 0.04528245412334642, phi_k_st: 0.0434956209357012, phi_k_sw: -0.07666212232053529, phi_a_st: 0.015236159690714539, dphi_il: -0.2438661538732801, bias: 0.7207624371523529}
      stance_knee: {phi_k_st: -0.1315967808143194, dphi_k_st: 0.02566784555784644, bias: 0.12721935315433394}
      swing_knee: {phi_k_sw: 0.09439871559981465, dphi_k_sw: -0.005296613468978688, bias: -0.13535658405564635}
      stance_ankle: {phi_b: -0.026562002978267062, phi_k_st: -0.07993528011400908, phi_a_st: 0.16908252905500742, phi_a_sw: 0.13421287266997362, dphi_t_st: 0.02209888847004292, dphi_il: 0.06157793559971243, dphi_k_st: -0.16424930753125017, dphi_a_st: 0.013773874254392762, dphi_a_sw: 0.03840366044822996, bias: -0.4001389199875669}
      swing_ankle: {phi_a_sw: -0.11923781846740675, dphi_a_sw: 0.05533770020349448, bias: -0.037683639499663336}
      hip_adduction: {phi_a_st: 0.07987728281603795, dphi_a_st: 0.07778876665474184, phi_roll: -0.0115453889772309, phi_yaw: -0.06739443783115882, phi_add: 0.056285094297090166, dphi_roll: 0.29871236140804946, dphi_yaw: 0.05262007179552327, dphi_add: 0.04283030761995729, bias: 0.156620480168771}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.921596091102832, inter_leg: 1.149048090734579, stance_knee: 1.0319040051231547, swing_knee: 1.0534154980402095, stance_ankle: 1.0266150902084392, swing_ankle: 0.9981863715338181, hip_adduction: 1.0156320455922796}
    pd_gains:
      upper_body: {kp: 36.85179958447157, kd: 1.069109625011505}
      inter_leg: {kp: 28.016170774999, kd: 0.2346696443049036}
      stance_knee: {kp: 39.60671133363958, kd: 1.2859395076080329}
      swing_knee: {kp: 2.6828582414785225, kd: 0.08415405682136423}
      stance_ankle: {kp: 34.44063923832519, kd: 0.44304143972721166}
      swing_ankle: {kp: 6.653373752408351, kd: 0.450797618275241}
      hip_adduction: {kp: 15.618022362271404, kd: 1.09663248106082}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13789491964253578, phi_a_st: 0.07313465606771567, dphi_b: -0.13227180043831785, dphi_k_st: 0.04811717276406476, dphi_k_sw: 0.10815820396673474, dphi_a_st: -0.09787765105653201, bias: -0.21465552613838765}
      inter_leg: {phi_t_st: 0.13437165738393736, phi_il: 0.062062205177771126, phi_k_st: 0.014599112840069841, phi_k_sw: -0.03220090981144492, phi_a_st: 0.025787941744417845, dphi_il: -0.23025963522441587, bias: 0.7154865952853242}
      stance_knee: {phi_k_st: -0.14020392282678948, dphi_k_st: 0.06704993490047492, bias: 0.11897443485388759}
      swing_knee: {phi_k_sw: 0.09430931697436412, dphi_k_sw: -0.016811863793702655, bias: -0.07558018815413951}
      stance_ankle: {phi_b: -0.01252696348610717, phi_k_st: -0.056403488662938366, phi_a_st: 0.1770183330913213, phi_a_sw: 0.14696044161769165, dphi_t_st: 0.036308181231415146, dphi_il: 0.0778425481827582, dphi_k_st: -0.14803214934273462, dphi_a_st: 0.015145351007275137, dphi_a_sw: 0.04346856751722183, bias: -0.39964652368709797}
      swing_ankle: {phi_a_sw: -0.05461009971719441, dphi_a_sw: 0.030292483537750037, bias: -0.01181250745223977}
      hip_adduction: {phi_a_st: 0.07280468811898866, dphi_a_st: 0.052274845195901684, phi_roll: -0.02462019192312779, phi_yaw: -0.09724278534600632, phi_add: 0.04077250783900199, dphi_roll: 0.2960747105530123, dphi_yaw: 0.07128343114878419, dphi_add: 0.05418607300390491, bias: 0.16194802534276326}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9715103197368731, inter_leg: 1.1331880228639484, stance_knee: 0.9782183770656595, swing_knee: 1.0502075905242303, stance_ankle: 0.9635658891654804, swing_ankle: 0.9726719808879041, hip_adduction: 1.0358344902610341}
    pd_gains:
      upper_body: {kp: 36.834176787992064, kd: 1.0756545766627714}
      inter_leg: {kp: 28.091141397070878, kd: 0.2568313114125991}
      stance_knee: {kp: 39.611155057084936, kd: 1.262488783861449}
      swing_knee: {kp: 2.6967947583675747, kd: 0.07189457067409967}
      stance_ankle: {kp: 34.43368309379265, kd: 0.45109902859047685}
      swing_ankle: {kp: 6.6841380663760575, kd: 0.4176851483711863}
      hip_adduction: {kp: 15.592716026174484, kd: 1.1032180167508656}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13871336973972043, phi_a_st: 0.054583173008364724, dphi_b: -0.1516037559751488, dphi_k_st: 0.05536941010879615, dphi_k_sw: 0.10412340495380087, dphi_a_st: -0.04916986459272103, bias: -0.21570052488909974}
      inter_leg: {phi_t_st: 0.14832567979391323, phi_il: 0.059214869377434164, phi_k_st: 0.014649063155244973, phi_k_sw: -0.07076595065090883, phi_a_st: 0.025338778769388073, dphi_il: -0.2549228814316319, bias: 0.7303637978052588}
      stance_knee: {phi_k_st: -0.14577837442061206, dphi_k_st: 0.010018280630721844, bias: 0.12616597754363298}
      swing_knee: {phi_k_sw: 0.10044494997797372, dphi_k_sw: -0.016565746731496786, bias: -0.07838429203666646}
      stance_ankle: {phi_b: -0.02559519780468117, phi_k_st: -0.04538520327961906, phi_a_st: 0.15047111242997935, phi_a_sw: 0.12381958952908187, dphi_t_st: 0.03194807445848962, dphi_il: 0.06665596624679704, dphi_k_st: -0.17093520333389753, dphi_a_st: 0.019528636627660738, dphi_a_sw: 0.052073835373538484, bias: -0.3925126779255312}
      swing_ankle: {phi_a_sw: -0.07499081013078465, dphi_a_sw: 0.03593006704173506, bias: -0.030962048407079203}
      hip_adduction: {phi_a_st: 0.07870431324242788, dphi_a_st: 0.055215167656989146, phi_roll: -0.031496129023964745, phi_yaw: -0.08032132715751832, phi_add: 0.08315043959923585, dphi_roll: 0.28332710135530886, dphi_yaw: 0.060876546988599387, dphi_add: 0.0521460203637997, bias: 0.17596630240759278}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9126547808924921, inter_leg: 1.122822697601686, stance_knee: 0.9976989545252273, swing_knee: 1.0339442470313611, stance_ankle: 0.9800142071084711, swing_ankle: 0.9840063328476988, hip_adduction: 1.0150222825665118}
    pd_gains:
      upper_body: {kp: 36.85295085217987, kd: 1.0911339628844032}
      inter_leg: {kp: 28.083364890878787, kd: 0.2320647071420421}
      stance_knee: {kp: 39.587383884631805, kd: 1.2999711208917029}
      swing_knee: {kp: 2.698675634303315, kd: 0.06971839914626077}
      stance_ankle: {kp: 34.38987533051082, kd: 0.4431189764148666}
      swing_ankle: {kp: 6.675580769150982, kd: 0.4483130114846575}
      hip_adduction: {kp: 15.577908948825359, kd: 1.0930994329698578}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.12884244104258422, phi_a_st: 0.07519848032246057, dphi_b: -0.12238697945345572, dphi_k_st: 0.05937045161118776, dphi_k_sw: 0.10371443363344945, dphi_a_st: -0.08511884055336093, bias: -0.2194303015483108}
      inter_leg: {phi_t_st: 0.16134262246090672, phi_il: 0.07163338407170977, phi_k_st: 0.006528536277273916, phi_k_sw: -0.06931561443746456, phi_a_st: 0.033469646076118464, dphi_il: -0.24970488511195912, bias: 0.7221431568446245}
      stance_knee: {phi_k_st: -0.1576861261023024, dphi_k_st: 0.06737037925400671, bias: 0.11438105786960145}
      swing_knee: {phi_k_sw: 0.09077558632264321, dphi_k_sw: -0.04568720424106069, bias: -0.10056296217633118}
      stance_ankle: {phi_b: -0.022993529535280395, phi_k_st: -0.05491809193901367, phi_a_st: 0.15896337650836825, phi_a_sw: 0.1274257339975587, dphi_t_st: 0.037856759840939405, dphi_il: 0.07203959182355359, dphi_k_st: -0.18322235297613101, dphi_a_st: -0.004630786040969634, dphi_a_sw: 0.052859120595578325, bias: -0.41442820143370496}
      swing_ankle: {phi_a_sw: -0.08756661747140027, dphi_a_sw: 0.06032871452514244, bias: -0.013392464667656308}
      hip_adduction: {phi_a_st: 0.07861613702926526, dphi_a_st: 0.03560567490442765, phi_roll: -0.018460102409661255, phi_yaw: -0.08307309375065662, phi_add: 0.12270567620393352, dphi_roll: 0.29797698594809297, dphi_yaw: 0.06291537031104479, dphi_add: 0.05384609746138476, bias: 0.17264631115850662}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9628115364393497, inter_leg: 1.1190229262648417, stance_knee: 0.9795089326114014, swing_knee: 1.0687067052494377, stance_ankle: 1.0150264363472872, swing_ankle: 0.9667857293160299, hip_adduction: 1.0242368866414224}
    pd_gains:
      upper_body: {kp: 36.822271703317796, kd: 1.0674463822743638}
      inter_leg: {kp: 28.091007024042714, kd: 0.2731358231414717}
      stance_knee: {kp: 39.61389734483689, kd: 1.2667398820341254}
      swing_knee: {kp: 2.6773144169001406, kd: 0.08354374151977395}
      stance_ankle: {kp: 34.39549874853816, kd: 0.4597734223144945}
      swing_ankle: {kp: 6.68551778759927, kd: 0.4313143166123042}
      hip_adduction: {kp: 15.555708560517607, kd: 1.100446663756503}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.15322555047071262, phi_a_st: 0.08556611486281182, dphi_b: -0.1570081035169625, dphi_k_st: 0.0659871567477715, dphi_k_sw: 0.07704209769881346, dphi_a_st: -0.08488923885473684, bias: -0.22952332431435257}
      inter_leg: {phi_t_st: 0.15515724567890218, phi_il: 0.058225011787487325, phi_k_st: 0.0017672372753105518, phi_k_sw: -0.05251436564179135, phi_a_st: 0.004452223460107119, dphi_il: -0.25291016113047166, bias: 0.7237266631372179}
      stance_knee: {phi_k_st: -0.11886560070369778, dphi_k_st: 0.07266305385964948, bias: 0.11611376872833974}
      swing_knee: {phi_k_sw: 0.09474440160550715, dphi_k_sw: -0.0722293536384269, bias: -0.10949908414077718}
      stance_ankle: {phi_b: -0.026450900838470667, phi_k_st: -0.05671175176686465, phi_a_st: 0.17714841467954046, phi_a_sw: 0.12891262243535545, dphi_t_st: 0.05650687717022435, dphi_il: 0.06523489846206791, dphi_k_st: -0.1621631231552564, dphi_a_st: -0.009893568493685442, dphi_a_sw: 0.032596385713678996, bias: -0.4043530644031981}
      swing_ankle: {phi_a_sw: -0.04126602425085437, dphi_a_sw: 0.022685567509741843, bias: -0.016826035857781835}
      hip_adduction: {phi_a_st: 0.05698106728852972, dphi_a_st: 0.046819859063092856, phi_roll: 0.0013462550655853741, phi_yaw: -0.09274760035608474, phi_add: 0.1137107101353773, dphi_roll: 0.3169793698244648, dphi_yaw: 0.06619287972247963, dphi_add: 0.08036506600089396, bias: 0.17116413105440564}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9320322293387964, inter_leg: 1.1308660250367684, stance_knee: 0.980634757631798, swing_knee: 1.0811743836815786, stance_ankle: 0.960598458229265, swing_ankle: 0.9735999974840567, hip_adduction: 1.0235792353530895}
    pd_gains:
      upper_body: {kp: 36.852291542955506, kd: 1.0936114794815155}
      inter_leg: {kp: 28.086886229723056, kd: 0.27106117452421435}
      stance_knee: {kp: 39.61662543231865, kd: 1.2616666466721072}
      swing_knee: {kp: 2.7057758613976186, kd: 0.06325830922028566}
      stance_ankle: {kp: 34.44055656653734, kd: 0.4680075341344173}
      swing_ankle: {kp: 6.677495885386309, kd: 0.4239945878971695}
      hip_adduction: {kp: 15.588021692873935, kd: 1.1108489608641348}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.14430049069239273, phi_a_st: 0.09206974425951188, dphi_b: -0.14827961947467705, dphi_k_st: 0.09938949325072256, dphi_k_sw: 0.08601714477274636, dphi_a_st: -0.0925592912990632, bias: -0.21767038597168448}
      inter_leg: {phi_t_st: 0.14563643236756876, phi_il: 0.062352911371595744, phi_k_st: 0.01619244783665421, phi_k_sw: -0.0581110876876762, phi_a_st: 0.018963789654481304, dphi_il: -0.2575826053455181, bias: 0.7005950331841245}
      stance_knee: {phi_k_st: -0.1197712346521083, dphi_k_st: 0.06729567463745603, bias: 0.1387659539043906}
      swing_knee: {phi_k_sw: 0.0961577876023514, dphi_k_sw: -0.00811177493648464, bias: -0.08586231763304684}
      stance_ankle: {phi_b: 0.0007814610776789577, phi_k_st: -0.06861095629971214, phi_a_st: 0.159557775676914, phi_a_sw: 0.13585227461730362, dphi_t_st: 0.0555745650056044, dphi_il: 0.06553621688640394, dphi_k_st: -0.15651842205866887, dphi_a_st: -0.00261793775867815, dphi_a_sw: 0.06425058877520132, bias: -0.38837718787719405}
      swing_ankle: {phi_a_sw: -0.11959026001493875, dphi_a_sw: 0.049403738627861904, bias: -0.0337414801155373}
      hip_adduction: {phi_a_st: 0.036976106949154715, dphi_a_st: 0.051926860629128525, phi_roll: -0.039490490768348124, phi_yaw: -0.09515306053026867, phi_add: 0.1050004013465395, dphi_roll: 0.2917597867360729, dphi_yaw: 0.06415526016949097, dphi_add: 0.05463110967393412, bias: 0.17990954797110617}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9396876674655583, inter_leg: 1.1445003750350613, stance_knee: 0.9739956763819367, swing_knee: 1.0565814246332568, stance_ankle: 0.9834042288981178, swing_ankle: 0.9776879651030728, hip_adduction: 0.9992692122869267}
    pd_gains:
      upper_body: {kp: 36.857684293436776, kd: 1.093774005538041}
      inter_leg: {kp: 28.019618609488855, kd: 0.24171022979305665}
      stance_knee: {kp: 39.64543868123469, kd: 1.2683973470657715}
      swing_knee: {kp: 2.6846160095402083, kd: 0.062380404132956216}
      stance_ankle: {kp: 34.43017414448465, kd: 0.4251102118998325}
      swing_ankle: {kp: 6.663810841386694, kd: 0.4460576657039028}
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
      upper_body: {phi_b: 0.13078702906529563, phi_a_st: 0.0877682717968584, dphi_b: -0.15580662007056484, dphi_k_st: 0.043293912000951104, dphi_k_sw: 0.10581377019514022, dphi_a_st: -0.07542636491231143, bias: -0.24164742431922975}
      inter_leg: {phi_t_st: 0.15206737791692784, phi_il: 0.05399359151683373, phi_k_st: 0.014883379474080565, phi_k_sw: -0.03634479859770484, phi_a_st: 0.03393021994989777, dphi_il: -0.25784921774019304, bias: 0.7295852928956391}
      stance_knee: {phi_k_st: -0.13558402810265147, dphi_k_st: 0.02737674783184181, bias: 0.14422572890946866}
      swing_knee: {phi_k_sw: 0.09583968489499388, dphi_k_sw: -0.016961213111797758, bias: -0.08677476470191635}
      stance_ankle: {phi_b: -0.012328978320053327, phi_k_st: -0.05980784125378026, phi_a_st: 0.1591322620474556, phi_a_sw: 0.12350138042116852, dphi_t_st: 0.039173160819920456, dphi_il: 0.05761946129225658, dphi_k_st: -0.16471710267590076, dphi_a_st: -0.01578756792093228, dphi_a_sw: 0.03992489995598657, bias: -0.4050150408456563}
      swing_ankle: {phi_a_sw: -0.045566547913703424, dphi_a_sw: 0.028137581741512534, bias: -0.034579892886587096}
      hip_adduction: {phi_a_st: 0.07487104253290143, dphi_a_st: 0.039665855145531934, phi_roll: -0.01785185244871326, phi_yaw: -0.08570534104573888, phi_add: 0.06693244009904124, dphi_roll: 0.26284634730568407, dphi_yaw: 0.038700182265437796, dphi_add: 0.06944091857311312, bias: 0.1402293326250492}

  - |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 3d
    mask: paper_sil3d
    output: angle
    output_scale: 1   # rad per unit of network output
    gait_initiation: false
    learning_rates: {upper_body: 0.9193127943776302, inter_leg: 1.0981148212441492, stance_knee: 1.0256640477127277, swing_knee: 1.0492776735171698, stance_ankle: 0.9561991546834991, swing_ankle: 1.000119530811944, hip_adduction: 1.0239834542769288}
    pd_gains:
      upper_body: {kp: 36.862076871947835, kd: 1.0807674453035494}
      inter_leg: {kp: 28.088234091025104, kd: 0.2574518812135117}
      stance_knee: {kp: 39.642856062100755, kd: 1.2648967485310612}
      swing_knee: {kp: 2.6815160416175656, kd: 0.08654901364069226}
      stance_ankle: {kp: 34.43907178422616, kd: 0.452660284106346}
      swing_ankle: {kp: 6.685189851457854, kd: 0.4429091582847056}
      hip_adduction: {kp: 15.55320862233975, kd: 1.109295618731893}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
      phi_a_st: {scale: 1.2732395447351628, shift: -0}
      phi_a_sw: {scale: 1.2732395447351628, shift: -0}
      dphi_b: {scale: 0.3333333333333333, shift: -0}
      dphi_t_st: {scale: 0.25, shift: -0}
      dphi_il: {scale: 0.1, shift: -0}
      dphi_k_st: {scale: 0.06666666666666667, shift: -0}
      dphi_k_sw: {scale: 0.06666666666666667, shift: -0}
      dphi_a_st: {scale: 0.1, shift: -0}
      dphi_a_sw: {scale: 0.1, shift: -0}
      phi_roll: {scale: 3.3333333333333335, shift: -0}
      phi_yaw: {scale: 3.3333333333333335, shift: -0}
      phi_add: {scale: 3.3333333333333335, shift: -0}
      phi_ar_st: {scale: 3.3333333333333335, shift: -0}
      phi_ar_sw: {scale: 3.3333333333333335, shift: -0}
      dphi_roll: {scale: 0.3333333333333333, shift: -0}
      dphi_yaw: {scale: 0.3333333333333333, shift: -0}
      dphi_add: {scale: 0.3333333333333333, shift: -0}
      dphi_ar_st: {scale: 0.2, shift: -0}
      dphi_ar_sw: {scale: 0.2, shift: -0}
      DS: {scale: 2, shift: -1}
    walk:
      upper_body: {phi_b: 0.13294996241197618, phi_a_st: 0.07025946727164786, dphi_b: -0.11740720992156993, dphi_k_st: 0.09752397852893843, dphi_k_sw: 0.1052941369915603, dphi_a_st: -0.0912375303066168, bias: -0.21306375153582527}
      inter_leg: {phi_t_st: 0.13595494470780262, phi_il: 0.06286770119610553, phi_k_st: 0.011632701828335014, phi_k_sw: -0.05784330786357394, phi_a_st: 0.008898171355706353, dphi_il: -0.2427230867530632, bias: 0.731596810220795}
      stance_knee: {phi_k_st: -0.11560589960871001, dphi_k_st: 0.06435092791187912, bias: 0.12016243698642423}
      swing_knee: {phi_k_sw: 0.08848972092673732, dphi_k_sw: -0.08029618436764922, bias: -0.13549327017252558}
      stance_ankle: {phi_b: -0.0242627674617164, phi_k_st: -0.0593370937425073, phi_a_st: 0.17889100529403196, phi_a_sw: 0.14182441195894416, dphi_t_st: 0.024543389768335054, dphi_il: 0.07949833893958323, dphi_k_st: -0.15307769918884928, dphi_a_st: 0.0028008301311403007, dphi_a_sw: 0.05234020379740121, bias: -0.4027009345673173}
      swing_ankle: {phi_a_sw: -0.11121428616764856, dphi_a_sw: 0.021681632563574697, bias: -0.029961362495472994}
      hip_adduction: {phi_a_st: 0.07014188937154245, dphi_a_st: 0.12880043964437043, phi_roll: -0.04733041289047263, phi_yaw: -0.09261811186115824, phi_add: 0.0305071665469349, dphi_roll: 0.3217499036456815, dphi_yaw: 0.06593836501990899, dphi_add: 0.04713539316782148, bias: 0.16415327181512365}

winners:
  {}
winner_tournament_mean:
  {}
checksum: a33dc34554514557
