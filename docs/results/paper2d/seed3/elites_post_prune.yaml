# tournament candidates: the best of each of the stage's last generations
- generation: 4528
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08273217967384912
    learning_rates: {upper_body: 0.9339436383578555, inter_leg: 0.5560589672495334, stance_knee: 1.1438623662812841, swing_knee: 0.5044161950767647, stance_ankle: 0.9891010395513995, swing_ankle: 1.2930655834227982}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4366780402282815, phi_t_st: 0.4592632473850932, phi_il: -0.4213422701865414, phi_k_st: -0.2928028810839638, phi_k_sw: -0.356799555474766, phi_a_st: 0.15444198639756848, phi_a_sw: 0.6751305862773936, dphi_b: 2.2299594099117876, bias: 0.34792716807180224}
      inter_leg: {phi_t_st: -0.7525131323422362, phi_il: -1.6729298104006436, phi_k_st: -0.3971704205689964, phi_a_st: 0.5875094303882035, phi_a_sw: 0.2636196260390315, dphi_b: 0.4940421952382083, dphi_il: -0.9948920129189082, bias: 0.9500272735507463}
      stance_knee: {phi_k_st: -3.1013074702262897, dphi_k_st: -2.293399379398922, bias: 3.1388651752520147}
      swing_knee: {phi_b: -0.28670686635735115, phi_il: 0.19114984810559002, phi_k_st: 0.1680332004848358, phi_k_sw: -0.23394769248443303, phi_a_st: -0.2783569586589983, dphi_t_st: -0.23521584566356055, dphi_il: -0.3257325762517682, dphi_k_sw: -0.5692994979044674, bias: -0.09989557525780714}
      stance_ankle: {phi_il: 0.3387915060165791, phi_k_st: 0.3899304142243662, phi_k_sw: -1.0533970260258088, phi_a_st: -2.696766882631062, phi_a_sw: 0.660991418850595, dphi_t_st: 0.7063091517156128, dphi_a_st: -0.7229236118114148, dphi_a_sw: 1.6068568641253302, DS: -0.5702932996038894, bias: 0.20971080079836768}
      swing_ankle: {phi_k_sw: -0.18336493517055538, phi_a_sw: -0.2413035063711671, dphi_t_st: 0.2945664507116525, dphi_a_sw: -0.4829936281762791, DS: -0.2919817491928421, bias: 0.08122727136579025}
    init:
      upper_body: {phi_b: -0.40345307168981803, phi_t_st: 0.14113285579589038, phi_il: -0.26981031108234727, phi_k_st: 0.03200485331061075, phi_k_sw: 0.013215379358088348, phi_a_st: -0.1692018745215044, phi_a_sw: -0.23428015943723246, dphi_b: -0.9390198860679334, bias: 0.17100005054158654}
      inter_leg: {phi_t_st: 0.13327491706114905, phi_il: 0.45669248472793067, phi_k_st: 0.09236602815795042, phi_a_st: -0.027529097392181068, phi_a_sw: 0.24288567181312215, dphi_b: 0.07520716520204622, dphi_il: -0.03124133395323268, bias: -0.16335560779615318}
      stance_knee: {phi_k_st: 0.47900126132984666, dphi_k_st: 0.3310285508977383, bias: -0.02268026417718057}
      swing_knee: {phi_b: 0.20419710489723938, phi_il: 0.030117022821007648, phi_k_st: -0.1415324448937353, phi_k_sw: 0.2558966610258931, phi_a_st: 0.1501230529284779, dphi_t_st: 0.08877472749824113, dphi_il: 0.04120824165280222, dphi_k_sw: -0.20130994079931397, bias: 0.22383820411899238}
      stance_ankle: {phi_il: 0.05973252043628014, phi_k_st: 0.01161576423490872, phi_k_sw: 0.023820395247540017, phi_a_st: -0.5522907527922698, phi_a_sw: 0.4209905941705834, dphi_t_st: 0.0742589286304859, dphi_a_st: -0.6155852368892757, dphi_a_sw: -0.3086115953479492, DS: -0.01955255566877686, bias: 0.6464837568088223}
      swing_ankle: {phi_k_sw: -0.026643914542352435, phi_a_sw: -0.5022935464536903, dphi_t_st: -0.09388947611936417, dphi_a_sw: -0.48626980925087254, DS: 0.3583146570266335, bias: 0.6144965157647707}

- generation: 4529
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09001354007757799
    learning_rates: {upper_body: 0.9204847485853009, inter_leg: 0.5431426708370893, stance_knee: 1.1164574437318988, swing_knee: 0.4855709794870839, stance_ankle: 1.0296186680653638, swing_ankle: 1.270732038807522}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4196705037573387, phi_t_st: 0.44610172327763115, phi_il: -0.43721237954507436, phi_k_st: -0.3108020623035694, phi_k_sw: -0.40753296523859756, phi_a_st: 0.19265012872035658, phi_a_sw: 0.6748086431688667, dphi_b: 2.22869873014478, bias: 0.40106872550269823}
      inter_leg: {phi_t_st: -0.7465779453516744, phi_il: -1.6940567002289781, phi_k_st: -0.40335272842991626, phi_a_st: 0.5962807628152758, phi_a_sw: 0.26592844661201603, dphi_b: 0.47070252861132744, dphi_il: -1.0021143048132213, bias: 0.9343471137130188}
      stance_knee: {phi_k_st: -3.0881480007265654, dphi_k_st: -2.307097319136659, bias: 3.1106974898867787}
      swing_knee: {phi_b: -0.2791756231877624, phi_il: 0.1871478854103823, phi_k_st: 0.17523304447705157, phi_k_sw: -0.2525861115744828, phi_a_st: -0.2719172687820125, dphi_t_st: -0.21733903266225085, dphi_il: -0.31843641132540146, dphi_k_sw: -0.5428909801785903, bias: -0.10734846384071188}
      stance_ankle: {phi_il: 0.33524234374536666, phi_k_st: 0.42339050498214076, phi_k_sw: -1.0657745616303285, phi_a_st: -2.686795911477807, phi_a_sw: 0.629906046777085, dphi_t_st: 0.6955322126768859, dphi_a_st: -0.7703460032825168, dphi_a_sw: 1.636261809374721, DS: -0.5661947376368921, bias: 0.20099799799144702}
      swing_ankle: {phi_k_sw: -0.2344999918066208, phi_a_sw: -0.25243255588719715, dphi_t_st: 0.2622766571038961, dphi_a_sw: -0.5290809676487954, DS: -0.26973084168383615, bias: 0.10783827693214387}
    init:
      upper_body: {phi_b: -0.38796955553447937, phi_t_st: 0.20822450194973796, phi_il: -0.2660198376908996, phi_k_st: 0.06562281517711058, phi_k_sw: 0.00298071406837691, phi_a_st: -0.16647602596000988, phi_a_sw: -0.22977049550025586, dphi_b: -0.9429124919040931, bias: 0.20976685938276987}
      inter_leg: {phi_t_st: 0.10793360950795672, phi_il: 0.4395276907155688, phi_k_st: 0.08465050563010504, phi_a_st: -0.04348096969937002, phi_a_sw: 0.23447859493078932, dphi_b: 0.07526712399257952, dphi_il: -0.0398611401463212, bias: -0.2136990635874305}
      stance_knee: {phi_k_st: 0.4095510155949091, dphi_k_st: 0.3024898720859809, bias: -0.0035888596123473935}
      swing_knee: {phi_b: 0.18426940915885054, phi_il: 0.017110300343512973, phi_k_st: -0.12401957613684333, phi_k_sw: 0.26185068439499587, phi_a_st: 0.16681044280737486, dphi_t_st: 0.09790043066412593, dphi_il: 0.023372319232159818, dphi_k_sw: -0.22440396290879344, bias: 0.23093971126361507}
      stance_ankle: {phi_il: 0.09324007539524636, phi_k_st: 0.030086274165415434, phi_k_sw: 0.02685560665681345, phi_a_st: -0.6285573230854915, phi_a_sw: 0.41888742949312074, dphi_t_st: 0.03208713666435106, dphi_a_st: -0.5715580772298869, dphi_a_sw: -0.30856026907891665, DS: 0.02868564709016717, bias: 0.6847895771209059}
      swing_ankle: {phi_k_sw: 0.008738216688268494, phi_a_sw: -0.5366629410908555, dphi_t_st: -0.07034227457620683, dphi_a_sw: -0.48503603849404736, DS: 0.3691984616571244, bias: 0.6145493566218162}

- generation: 4530
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.23354386420711393
    learning_rates: {upper_body: 0.923394460203179, inter_leg: 0.5322076834215432, stance_knee: 1.1704130823437613, swing_knee: 0.4952613004833258, stance_ankle: 1.0481002588307156, swing_ankle: 1.2694829437881971}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4314077759374115, phi_t_st: 0.45247412122449954, phi_il: -0.4065595571599607, phi_k_st: -0.30816431895715213, phi_k_sw: -0.39260703658098867, phi_a_st: 0.17001354307650668, phi_a_sw: 0.6677839775489298, dphi_b: 2.2408396606988528, bias: 0.3676602209562302}
      inter_leg: {phi_t_st: -0.7461675042740921, phi_il: -1.6808925069718275, phi_k_st: -0.41474441387855643, phi_a_st: 0.5844961542214288, phi_a_sw: 0.26382998934190016, dphi_b: 0.4719478740269131, dphi_il: -1.006421044934685, bias: 0.9448545904487448}
      stance_knee: {phi_k_st: -3.1218782299487486, dphi_k_st: -2.3036205599561637, bias: 3.123193537550754}
      swing_knee: {phi_b: -0.29769135357924487, phi_il: 0.20092632896335025, phi_k_st: 0.16793935527239706, phi_k_sw: -0.2501812445642008, phi_a_st: -0.2616745282266425, dphi_t_st: -0.22496446586958188, dphi_il: -0.33435243081178506, dphi_k_sw: -0.5360180724514906, bias: -0.11053345611282375}
      stance_ankle: {phi_il: 0.33057987366274094, phi_k_st: 0.41669310678221566, phi_k_sw: -1.045934228477168, phi_a_st: -2.658184705769998, phi_a_sw: 0.6851856695289021, dphi_t_st: 0.684981160009129, dphi_a_st: -0.7105599919343716, dphi_a_sw: 1.6307873690892827, DS: -0.5477704635243199, bias: 0.20966234793509964}
      swing_ankle: {phi_k_sw: -0.21677474713637268, phi_a_sw: -0.24015716328032558, dphi_t_st: 0.29324370903895297, dphi_a_sw: -0.5073328379072348, DS: -0.2896446236474185, bias: 0.09927010973290118}
    init:
      upper_body: {phi_b: -0.37723419330093466, phi_t_st: 0.19316630329467052, phi_il: -0.22279622050586534, phi_k_st: 0.05352614065609387, phi_k_sw: -0.01278947411531223, phi_a_st: -0.17345803438569063, phi_a_sw: -0.20879439234025318, dphi_b: -0.9340357823990004, bias: 0.1312004036092623}
      inter_leg: {phi_t_st: 0.11817157945034489, phi_il: 0.46876222445431837, phi_k_st: 0.09012205005387787, phi_a_st: -0.04303941683730015, phi_a_sw: 0.23937651923082287, dphi_b: 0.07331213870772675, dphi_il: -0.05218836862849734, bias: -0.16981410448974815}
      stance_knee: {phi_k_st: 0.4001994626797194, dphi_k_st: 0.33702723506303756, bias: -0.021224543305446958}
      swing_knee: {phi_b: 0.22083837627620267, phi_il: 0.027668137216489575, phi_k_st: -0.1196743852646253, phi_k_sw: 0.26553682835273407, phi_a_st: 0.16174494123912214, dphi_t_st: 0.10961109146772165, dphi_il: 0.05435336402261767, dphi_k_sw: -0.22657370158071616, bias: 0.22970608279960375}
      stance_ankle: {phi_il: 0.09789960423656463, phi_k_st: 0.03321237908146292, phi_k_sw: 0.020898345567878028, phi_a_st: -0.5695976738932518, phi_a_sw: 0.42613987138809195, dphi_t_st: 0.06568015557708216, dphi_a_st: -0.6084629503675308, dphi_a_sw: -0.3064614009275394, DS: -0.0010539832443802024, bias: 0.6853865122064794}
      swing_ankle: {phi_k_sw: 0.026682632513606783, phi_a_sw: -0.5337856565388943, dphi_t_st: -0.0348248373155308, dphi_a_sw: -0.4802457458965737, DS: 0.3522751596969853, bias: 0.6140523758212533}

- generation: 4531
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1584811121472157
    learning_rates: {upper_body: 0.9163893901436934, inter_leg: 0.5201754011849482, stance_knee: 1.177882761812215, swing_knee: 0.49827925581555205, stance_ankle: 1.0136833741529425, swing_ankle: 1.2774158016282777}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4183238610392412, phi_t_st: 0.45053093538213984, phi_il: -0.4469322879947878, phi_k_st: -0.26278914769779854, phi_k_sw: -0.40208417771026883, phi_a_st: 0.17064628226025605, phi_a_sw: 0.6679338455506473, dphi_b: 2.2254616550703985, bias: 0.3572996434597735}
      inter_leg: {phi_t_st: -0.7457555286757918, phi_il: -1.67322149498702, phi_k_st: -0.40969337580727744, phi_a_st: 0.5880584600730379, phi_a_sw: 0.2585859007888098, dphi_b: 0.48947869064055266, dphi_il: -0.9997836958810419, bias: 0.9333578230857446}
      stance_knee: {phi_k_st: -3.0950554308286553, dphi_k_st: -2.286487489525695, bias: 3.094759988717066}
      swing_knee: {phi_b: -0.3036910589736027, phi_il: 0.1805502200475029, phi_k_st: 0.17584324570841203, phi_k_sw: -0.24476613605820619, phi_a_st: -0.2808820115797132, dphi_t_st: -0.23091790983956542, dphi_il: -0.32635439084696466, dphi_k_sw: -0.5565607913277562, bias: -0.10910606851465202}
      stance_ankle: {phi_il: 0.3242949420739824, phi_k_st: 0.4465202258033971, phi_k_sw: -1.0452923927271325, phi_a_st: -2.6761464333194067, phi_a_sw: 0.6002944592047683, dphi_t_st: 0.6905066175118469, dphi_a_st: -0.767720537573344, dphi_a_sw: 1.573697228425697, DS: -0.5702797364011863, bias: 0.20994160974688492}
      swing_ankle: {phi_k_sw: -0.23647500818739842, phi_a_sw: -0.2649266630228519, dphi_t_st: 0.2655877506195947, dphi_a_sw: -0.5331537708395081, DS: -0.26187254698441104, bias: 0.10320189466029472}
    init:
      upper_body: {phi_b: -0.3908016491573073, phi_t_st: 0.20012219773786732, phi_il: -0.285288263782489, phi_k_st: 0.022599096608630555, phi_k_sw: -0.020529754965397117, phi_a_st: -0.14107591794646523, phi_a_sw: -0.2156948387272641, dphi_b: -0.9393401114039082, bias: 0.14066844245640187}
      inter_leg: {phi_t_st: 0.11934233362848082, phi_il: 0.43697049042552893, phi_k_st: 0.0934634516069581, phi_a_st: -0.04545703002987736, phi_a_sw: 0.21512683875573224, dphi_b: 0.05835576482600946, dphi_il: -0.0479461806409075, bias: -0.21417420000881066}
      stance_knee: {phi_k_st: 0.44293611174006764, dphi_k_st: 0.32124861258633386, bias: -0.0971068424191549}
      swing_knee: {phi_b: 0.21696778723154417, phi_il: 0.01851695569289051, phi_k_st: -0.11784281301404316, phi_k_sw: 0.25997598315549125, phi_a_st: 0.1486455971480982, dphi_t_st: 0.07370315869171135, dphi_il: 0.02097719482169646, dphi_k_sw: -0.2185392378841693, bias: 0.22911871794387367}
      stance_ankle: {phi_il: 0.09539808484463323, phi_k_st: 0.04699720970255021, phi_k_sw: 0.0018321722103056721, phi_a_st: -0.6303578770898015, phi_a_sw: 0.3946118922874811, dphi_t_st: 0.028400052025326694, dphi_a_st: -0.5879437138114955, dphi_a_sw: -0.2904731078435662, DS: 0.01744347103690003, bias: 0.6831287948005148}
      swing_ankle: {phi_k_sw: -0.006359619223470915, phi_a_sw: -0.39991440083297053, dphi_t_st: -0.06210188251612033, dphi_a_sw: -0.537568151801889, DS: 0.36593142032200643, bias: 0.6220362619388972}

- generation: 4532
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.08517624700204086
    learning_rates: {upper_body: 0.9054114375145199, inter_leg: 0.5558770470684616, stance_knee: 1.17773901513509, swing_knee: 0.5007177450073346, stance_ankle: 1.0184968503343497, swing_ankle: 1.2800644252635924}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4421630664636547, phi_t_st: 0.46565771114790017, phi_il: -0.4157479139879856, phi_k_st: -0.29644444549754057, phi_k_sw: -0.42037225605160433, phi_a_st: 0.16833245235221755, phi_a_sw: 0.6759048353275441, dphi_b: 2.2443096501570325, bias: 0.37363067837097524}
      inter_leg: {phi_t_st: -0.736318838952042, phi_il: -1.67155580516433, phi_k_st: -0.41514261303270267, phi_a_st: 0.5805698882772321, phi_a_sw: 0.259797299482945, dphi_b: 0.4881262614905457, dphi_il: -0.9897252242115435, bias: 0.9474144763486969}
      stance_knee: {phi_k_st: -3.12481415438791, dphi_k_st: -2.27398082967059, bias: 3.104616469954011}
      swing_knee: {phi_b: -0.2837193666717406, phi_il: 0.1858788081882073, phi_k_st: 0.16976757485994803, phi_k_sw: -0.25005446130702874, phi_a_st: -0.2739310281695564, dphi_t_st: -0.22986714596953592, dphi_il: -0.3226258052507757, dphi_k_sw: -0.541613956009067, bias: -0.10902542943268728}
      stance_ankle: {phi_il: 0.34798390264469203, phi_k_st: 0.4211824881313641, phi_k_sw: -1.023324556497098, phi_a_st: -2.679862743011189, phi_a_sw: 0.6571660403676197, dphi_t_st: 0.6932692958319201, dphi_a_st: -0.7745079460223034, dphi_a_sw: 1.616013722757757, DS: -0.566164537872022, bias: 0.20162362452178134}
      swing_ankle: {phi_k_sw: -0.19456764408421265, phi_a_sw: -0.21847841407224122, dphi_t_st: 0.2588833458732916, dphi_a_sw: -0.49329148468669237, DS: -0.29043485810866226, bias: 0.06419150235095394}
    init:
      upper_body: {phi_b: -0.4150477558441248, phi_t_st: 0.19613511324720134, phi_il: -0.2171643527530592, phi_k_st: 0.07178416978295887, phi_k_sw: -0.005220198915097708, phi_a_st: -0.1502482987394489, phi_a_sw: -0.21097082868640277, dphi_b: -0.9237395625707471, bias: 0.17921100331808046}
      inter_leg: {phi_t_st: 0.12232485733862923, phi_il: 0.4329332794161255, phi_k_st: 0.09511479441114194, phi_a_st: -0.04894909437017094, phi_a_sw: 0.2329078810751412, dphi_b: 0.09298417852075488, dphi_il: -0.04567143833374367, bias: -0.15677738478489844}
      stance_knee: {phi_k_st: 0.4044869380904916, dphi_k_st: 0.2926968903317654, bias: -0.09867383485700013}
      swing_knee: {phi_b: 0.181106618168812, phi_il: 0.017920498440725026, phi_k_st: -0.1324128547632656, phi_k_sw: 0.2533090012545885, phi_a_st: 0.14956016742568354, dphi_t_st: 0.11740644078089033, dphi_il: 0.01972374608431402, dphi_k_sw: -0.21476926169032085, bias: 0.23611077436839378}
      stance_ankle: {phi_il: 0.06277538232177741, phi_k_st: 0.012509091657054938, phi_k_sw: 0.012246483644647685, phi_a_st: -0.5334603056419658, phi_a_sw: 0.41605539845153694, dphi_t_st: 0.04103073967822559, dphi_a_st: -0.5746744899399182, dphi_a_sw: -0.32576407527462653, DS: 0.02930369909682682, bias: 0.6571236368738036}
      swing_ankle: {phi_k_sw: -0.03520065112913219, phi_a_sw: -0.5058752144021006, dphi_t_st: -0.04158050434027368, dphi_a_sw: -0.48448113729094705, DS: 0.3715316436017452, bias: 0.6230123787009553}

- generation: 4533
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09236484119604248
    learning_rates: {upper_body: 0.9023044704929822, inter_leg: 0.5328872937172593, stance_knee: 1.1969868368788612, swing_knee: 0.5123093067960615, stance_ankle: 1.0209694210099645, swing_ankle: 1.270377390881979}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4359148754777187, phi_t_st: 0.4097793440740933, phi_il: -0.4164591293447151, phi_k_st: -0.2588452550541983, phi_k_sw: -0.4009139495207503, phi_a_st: 0.19273958722973084, phi_a_sw: 0.6564523343942097, dphi_b: 2.2304074797088083, bias: 0.36212861938781904}
      inter_leg: {phi_t_st: -0.7395532540562334, phi_il: -1.6675887653720487, phi_k_st: -0.40680485199197053, phi_a_st: 0.5801310111887779, phi_a_sw: 0.25626815348340526, dphi_b: 0.48880293860708945, dphi_il: -0.9872084495277742, bias: 0.9449325463820587}
      stance_knee: {phi_k_st: -3.0880995454448557, dphi_k_st: -2.2998351413682565, bias: 3.11580353978329}
      swing_knee: {phi_b: -0.30850181069194516, phi_il: 0.18546438906637977, phi_k_st: 0.17090410122961638, phi_k_sw: -0.24980169619601264, phi_a_st: -0.2839235023157611, dphi_t_st: -0.22253257904918783, dphi_il: -0.33663316988230446, dphi_k_sw: -0.5364184045313156, bias: -0.09502984971789338}
      stance_ankle: {phi_il: 0.36262937468177886, phi_k_st: 0.4243569870854825, phi_k_sw: -1.0157356113113711, phi_a_st: -2.6999796312528743, phi_a_sw: 0.659481128372273, dphi_t_st: 0.7050584439725492, dphi_a_st: -0.76260346721392, dphi_a_sw: 1.6126954521480767, DS: -0.6002725711416419, bias: 0.218606893156579}
      swing_ankle: {phi_k_sw: -0.19765901536876118, phi_a_sw: -0.22884355932315925, dphi_t_st: 0.28841689081713473, dphi_a_sw: -0.5332255473209185, DS: -0.29411041795777565, bias: 0.07088795142443831}
    init:
      upper_body: {phi_b: -0.374091598421128, phi_t_st: 0.14440695877655288, phi_il: -0.22282050931731776, phi_k_st: 0.047708079258045794, phi_k_sw: -0.015956596546178103, phi_a_st: -0.18289775947503747, phi_a_sw: -0.2080345399536184, dphi_b: -0.9391115028700602, bias: 0.16871742907765386}
      inter_leg: {phi_t_st: 0.12241040333066351, phi_il: 0.4394613285577339, phi_k_st: 0.08702025322897526, phi_a_st: -0.04874277676803663, phi_a_sw: 0.21449655357590458, dphi_b: 0.062390358877660756, dphi_il: -0.04977915076102035, bias: -0.21158618347551553}
      stance_knee: {phi_k_st: 0.4818082428482081, dphi_k_st: 0.31244408873383356, bias: -0.07228662296156682}
      swing_knee: {phi_b: 0.22286131177227236, phi_il: 0.015280131035497933, phi_k_st: -0.12284295635965876, phi_k_sw: 0.2656405437936637, phi_a_st: 0.15012433667880462, dphi_t_st: 0.11283543124927929, dphi_il: -0.0025192397976312834, dphi_k_sw: -0.2248471382412271, bias: 0.22957323408740643}
      stance_ankle: {phi_il: 0.051545075917846656, phi_k_st: 0.005358624119158729, phi_k_sw: -0.00019446855783496718, phi_a_st: -0.5495234452929764, phi_a_sw: 0.4119164263408963, dphi_t_st: 0.07349782242541542, dphi_a_st: -0.6106856672145868, dphi_a_sw: -0.32759856080988686, DS: -0.004691746159407169, bias: 0.691649938590095}
      swing_ankle: {phi_k_sw: -0.005815194864865321, phi_a_sw: -0.5208141434708726, dphi_t_st: -0.05879088011160136, dphi_a_sw: -0.5345277856062194, DS: 0.3560867178832988, bias: 0.6248757140223434}

- generation: 4534
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.3346925172213325
    learning_rates: {upper_body: 0.91319448376383, inter_leg: 0.5098011220880062, stance_knee: 1.173818801362107, swing_knee: 0.49791307780664523, stance_ankle: 1.0330537384358613, swing_ankle: 1.2659969550923456}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4047332582424616, phi_t_st: 0.4544746235158223, phi_il: -0.44446667720550853, phi_k_st: -0.2562261758924193, phi_k_sw: -0.3989465052997103, phi_a_st: 0.16690335664294118, phi_a_sw: 0.6682617376429739, dphi_b: 2.2275623390120214, bias: 0.3567592335129052}
      inter_leg: {phi_t_st: -0.7498392282540167, phi_il: -1.674386212070867, phi_k_st: -0.41139695198935017, phi_a_st: 0.5835006715306629, phi_a_sw: 0.25476229281219065, dphi_b: 0.4849042402445539, dphi_il: -1.004771101115649, bias: 0.938619990252334}
      stance_knee: {phi_k_st: -3.1020288600996975, dphi_k_st: -2.287896608900726, bias: 3.12299282286731}
      swing_knee: {phi_b: -0.3011271585428125, phi_il: 0.19326569720962952, phi_k_st: 0.17269188970419164, phi_k_sw: -0.2425564411841056, phi_a_st: -0.27612384148920494, dphi_t_st: -0.23165840791283068, dphi_il: -0.32194579076807467, dphi_k_sw: -0.5433462879897121, bias: -0.12192615544608872}
      stance_ankle: {phi_il: 0.2965028278893755, phi_k_st: 0.46407731516928713, phi_k_sw: -1.048360319945758, phi_a_st: -2.6720344818077386, phi_a_sw: 0.6035216328056917, dphi_t_st: 0.7001637239671059, dphi_a_st: -0.7526608274354671, dphi_a_sw: 1.5689349093139258, DS: -0.5746629663334215, bias: 0.2141150478408682}
      swing_ankle: {phi_k_sw: -0.23312972266752705, phi_a_sw: -0.2602307474144371, dphi_t_st: 0.2649340078462123, dphi_a_sw: -0.5299666964479081, DS: -0.28593549855854367, bias: 0.07942701828675054}
    init:
      upper_body: {phi_b: -0.40189730606761714, phi_t_st: 0.19325903583862752, phi_il: -0.27272412090561, phi_k_st: 0.008359700543405398, phi_k_sw: -0.017401493762963433, phi_a_st: -0.1320116872950129, phi_a_sw: -0.20557369933294078, dphi_b: -0.9424864297017913, bias: 0.15674464459859178}
      inter_leg: {phi_t_st: 0.11595608636593788, phi_il: 0.447490244762425, phi_k_st: 0.08647544570392969, phi_a_st: -0.058567293162962684, phi_a_sw: 0.21563684829218038, dphi_b: 0.061935409861739336, dphi_il: -0.044881706046787054, bias: -0.21348238743905076}
      stance_knee: {phi_k_st: 0.43993581691090566, dphi_k_st: 0.32373397927654174, bias: -0.11027312170015809}
      swing_knee: {phi_b: 0.21197052171564498, phi_il: 0.018158282903747592, phi_k_st: -0.12163797238014877, phi_k_sw: 0.26020794569593064, phi_a_st: 0.1525860350864702, dphi_t_st: 0.0775517677410161, dphi_il: 0.029422244403529085, dphi_k_sw: -0.21457687020276742, bias: 0.23034646111813414}
      stance_ankle: {phi_il: 0.12509396868856928, phi_k_st: 0.052871263181205774, phi_k_sw: 0.011491196517170742, phi_a_st: -0.6245810104408035, phi_a_sw: 0.38421339042267616, dphi_t_st: 0.019304066407427895, dphi_a_st: -0.5872616808851504, dphi_a_sw: -0.2691585657119815, DS: 0.008148479697398361, bias: 0.6808213198605133}
      swing_ankle: {phi_k_sw: -0.030560650778571, phi_a_sw: -0.38142649558326536, dphi_t_st: -0.07440056382994956, dphi_a_sw: -0.544774188280282, DS: 0.3689156660502912, bias: 0.6336019551301109}

- generation: 4535
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.11733442607769959
    learning_rates: {upper_body: 0.9240903364276529, inter_leg: 0.5080230598347302, stance_knee: 1.160685930255415, swing_knee: 0.4999511869555267, stance_ankle: 0.9956793658990171, swing_ankle: 1.2694340878580874}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4262156765099028, phi_t_st: 0.4391767341801211, phi_il: -0.41121688889888397, phi_k_st: -0.26366253531511324, phi_k_sw: -0.3815118222734163, phi_a_st: 0.17846511130713566, phi_a_sw: 0.6385391979769888, dphi_b: 2.235644535602126, bias: 0.3608050268350868}
      inter_leg: {phi_t_st: -0.7496385851693799, phi_il: -1.6667263938137529, phi_k_st: -0.41440001367817797, phi_a_st: 0.583136977397202, phi_a_sw: 0.26520646478410115, dphi_b: 0.4960099044084097, dphi_il: -0.9896112919172512, bias: 0.9473367540697095}
      stance_knee: {phi_k_st: -3.092239714144024, dphi_k_st: -2.288377489773845, bias: 3.1408421946680463}
      swing_knee: {phi_b: -0.30535926494071775, phi_il: 0.20314518943202473, phi_k_st: 0.17042216602136498, phi_k_sw: -0.23487207131894597, phi_a_st: -0.27521170914792065, dphi_t_st: -0.2366321547221556, dphi_il: -0.3224901857497516, dphi_k_sw: -0.5427704887801901, bias: -0.1153851426772481}
      stance_ankle: {phi_il: 0.32217796384440317, phi_k_st: 0.45626916400869055, phi_k_sw: -1.0331540720745944, phi_a_st: -2.6839388702612137, phi_a_sw: 0.6394015800528788, dphi_t_st: 0.688687606777184, dphi_a_st: -0.7355737631623168, dphi_a_sw: 1.6362912044752715, DS: -0.5983019129169724, bias: 0.18308835106122684}
      swing_ankle: {phi_k_sw: -0.21578209644691745, phi_a_sw: -0.24046356663307353, dphi_t_st: 0.26815024794555614, dphi_a_sw: -0.47716898448237266, DS: -0.2829251029685785, bias: 0.06574918862775835}
    init:
      upper_body: {phi_b: -0.3869729394178969, phi_t_st: 0.21589242386270532, phi_il: -0.22159768318440126, phi_k_st: 0.006447684465398741, phi_k_sw: -0.023288200391457785, phi_a_st: -0.1523472514618319, phi_a_sw: -0.21104761554296084, dphi_b: -0.9454497704468007, bias: 0.15340095576070978}
      inter_leg: {phi_t_st: 0.13156860833937278, phi_il: 0.4456211527044705, phi_k_st: 0.09502482453887719, phi_a_st: -0.057408531787110556, phi_a_sw: 0.2334171431018074, dphi_b: 0.06401054341559885, dphi_il: -0.044256407235005284, bias: -0.16557350281259142}
      stance_knee: {phi_k_st: 0.3932092812213905, dphi_k_st: 0.3055113684318779, bias: -0.06961381671512164}
      swing_knee: {phi_b: 0.21573111202831413, phi_il: 0.016821771333914763, phi_k_st: -0.12060610556280571, phi_k_sw: 0.2625813325174622, phi_a_st: 0.14851124858792325, dphi_t_st: 0.0763116889630446, dphi_il: 0.011926138241578219, dphi_k_sw: -0.21624467289109509, bias: 0.23157348039499087}
      stance_ankle: {phi_il: 0.0874590337683569, phi_k_st: 0.035657319119214506, phi_k_sw: 0.011064289383207982, phi_a_st: -0.6264243870356297, phi_a_sw: 0.4128598815865916, dphi_t_st: 0.023379242018569432, dphi_a_st: -0.6218574745730253, dphi_a_sw: -0.3174155942800735, DS: -0.004898934601450792, bias: 0.6952314686434041}
      swing_ankle: {phi_k_sw: -0.010411140221145476, phi_a_sw: -0.5395819535835228, dphi_t_st: -0.08521341950169894, dphi_a_sw: -0.513266122566614, DS: 0.32558434372677203, bias: 0.6182581390607015}

- generation: 4536
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2123658180033129
    learning_rates: {upper_body: 0.9251865894843594, inter_leg: 0.5213788271204919, stance_knee: 1.1773664493070548, swing_knee: 0.48473058945873737, stance_ankle: 0.9814089027669004, swing_ankle: 1.2620735202109026}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4197177408264308, phi_t_st: 0.4434999738683552, phi_il: -0.3968835256273461, phi_k_st: -0.2320149304320309, phi_k_sw: -0.3714178952236531, phi_a_st: 0.1631537663696211, phi_a_sw: 0.6825769639232406, dphi_b: 2.237226799062028, bias: 0.39024339127554186}
      inter_leg: {phi_t_st: -0.7349568639007069, phi_il: -1.6686451828445976, phi_k_st: -0.4009845346439073, phi_a_st: 0.5821208941860718, phi_a_sw: 0.24844074080008496, dphi_b: 0.4850326011176696, dphi_il: -0.9957937558906227, bias: 0.9510620092200425}
      stance_knee: {phi_k_st: -3.097041392552645, dphi_k_st: -2.3211482859832047, bias: 3.122057699161269}
      swing_knee: {phi_b: -0.30535323817950805, phi_il: 0.19126282431097855, phi_k_st: 0.1658753294441761, phi_k_sw: -0.24510768278859282, phi_a_st: -0.2745031596681004, dphi_t_st: -0.2395940386864495, dphi_il: -0.32922735060378927, dphi_k_sw: -0.5521081798134764, bias: -0.1184928201544218}
      stance_ankle: {phi_il: 0.3130610587727142, phi_k_st: 0.46065104647940947, phi_k_sw: -1.0440947945747017, phi_a_st: -2.681046672087433, phi_a_sw: 0.6089870558782063, dphi_t_st: 0.7429232303149889, dphi_a_st: -0.7347114820758532, dphi_a_sw: 1.6127209761091295, DS: -0.5616860543290056, bias: 0.1847988002134749}
      swing_ankle: {phi_k_sw: -0.17833511687841258, phi_a_sw: -0.2683022252069448, dphi_t_st: 0.27480374282884645, dphi_a_sw: -0.5462404933342557, DS: -0.2815444741704437, bias: 0.0868590517112052}
    init:
      upper_body: {phi_b: -0.3791470773791336, phi_t_st: 0.20267137070370478, phi_il: -0.2546420139526314, phi_k_st: 0.04158062545780367, phi_k_sw: -0.021633611767944125, phi_a_st: -0.15441299140790468, phi_a_sw: -0.22018199607449576, dphi_b: -0.9259831817086843, bias: 0.1981028925322878}
      inter_leg: {phi_t_st: 0.10470860663696961, phi_il: 0.4653114270578777, phi_k_st: 0.09527528084324276, phi_a_st: -0.03206734509340214, phi_a_sw: 0.21361948917003865, dphi_b: 0.05435720996866851, dphi_il: -0.043051688838151185, bias: -0.16916967050885104}
      stance_knee: {phi_k_st: 0.46057040080706935, dphi_k_st: 0.35595480167483423, bias: -0.08626421454949774}
      swing_knee: {phi_b: 0.21239478154140584, phi_il: 0.043632858749364, phi_k_st: -0.11886009940433515, phi_k_sw: 0.26245412966709436, phi_a_st: 0.15795316380664592, dphi_t_st: 0.07278493061014081, dphi_il: 0.01492489735729292, dphi_k_sw: -0.2162584693400169, bias: 0.2175601541026959}
      stance_ankle: {phi_il: 0.09149234123214325, phi_k_st: 0.052556967487500786, phi_k_sw: 0.030816654381646505, phi_a_st: -0.6219908193631838, phi_a_sw: 0.38100379059792494, dphi_t_st: 0.020871783775702143, dphi_a_st: -0.6231562328856425, dphi_a_sw: -0.33595434924411355, DS: 0.014215544086051399, bias: 0.6789385526988356}
      swing_ankle: {phi_k_sw: -0.03472623942330446, phi_a_sw: -0.5361696414627155, dphi_t_st: -0.057499539513088206, dphi_a_sw: -0.5595628401175182, DS: 0.34738100581447745, bias: 0.6038824713622654}

- generation: 4537
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.11883438949926128
    learning_rates: {upper_body: 0.8896178097320077, inter_leg: 0.5314293425101786, stance_knee: 1.125265432256837, swing_knee: 0.47889626640223915, stance_ankle: 1.0043391852757526, swing_ankle: 1.266972509034969}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4194049677761769, phi_t_st: 0.4441218640229551, phi_il: -0.4128730163514622, phi_k_st: -0.2542059392398558, phi_k_sw: -0.415607690303205, phi_a_st: 0.1536614774934575, phi_a_sw: 0.6562356085270203, dphi_b: 2.2312260070744996, bias: 0.35851116200556377}
      inter_leg: {phi_t_st: -0.7552772826561592, phi_il: -1.6732792860906016, phi_k_st: -0.41826176553587074, phi_a_st: 0.5831722074194519, phi_a_sw: 0.25642457014105835, dphi_b: 0.47452694996360495, dphi_il: -0.982100484299721, bias: 0.9427197237336247}
      stance_knee: {phi_k_st: -3.090140914887715, dphi_k_st: -2.3074720078962656, bias: 3.107828249947764}
      swing_knee: {phi_b: -0.2668346722053838, phi_il: 0.1877375321624496, phi_k_st: 0.15816135853520566, phi_k_sw: -0.24691949951658682, phi_a_st: -0.2760371822679611, dphi_t_st: -0.22295804025871252, dphi_il: -0.3228348950304501, dphi_k_sw: -0.555724431305197, bias: -0.09170741872416775}
      stance_ankle: {phi_il: 0.3563133471525709, phi_k_st: 0.45249925175553146, phi_k_sw: -1.0395009389163719, phi_a_st: -2.6934820218637383, phi_a_sw: 0.6121590066278663, dphi_t_st: 0.7063168336073371, dphi_a_st: -0.7503944660797228, dphi_a_sw: 1.5690454092737953, DS: -0.5614986387435842, bias: 0.217175116753378}
      swing_ankle: {phi_k_sw: -0.20088562301241175, phi_a_sw: -0.26808631321732124, dphi_t_st: 0.25223608725194624, dphi_a_sw: -0.531678924559582, DS: -0.27899851183011676, bias: 0.07663408830342477}
    init:
      upper_body: {phi_b: -0.385894559663885, phi_t_st: 0.20140552198252207, phi_il: -0.27927402576524096, phi_k_st: 0.023994209066849133, phi_k_sw: -0.010396679712133306, phi_a_st: -0.15239730908132512, phi_a_sw: -0.2344441668058298, dphi_b: -0.9509024339615683, bias: 0.16046072989896215}
      inter_leg: {phi_t_st: 0.10915973056299494, phi_il: 0.4723003470201595, phi_k_st: 0.08203216322455675, phi_a_st: -0.06260584622240487, phi_a_sw: 0.2192241641767607, dphi_b: 0.07862508348413338, dphi_il: -0.034839374141361464, bias: -0.16497142843666973}
      stance_knee: {phi_k_st: 0.41469720896464213, dphi_k_st: 0.32015931856542973, bias: -0.08696478469079025}
      swing_knee: {phi_b: 0.23652377474225666, phi_il: 0.029933553956759236, phi_k_st: -0.1259318740462192, phi_k_sw: 0.2653284482451547, phi_a_st: 0.1433338626829065, dphi_t_st: 0.06793628432739177, dphi_il: 0.015689449184209028, dphi_k_sw: -0.2152929289985975, bias: 0.23036049964630675}
      stance_ankle: {phi_il: 0.047569458273893625, phi_k_st: 0.050010240859716074, phi_k_sw: 0.048925076105384914, phi_a_st: -0.5553201015198583, phi_a_sw: 0.3840881490053213, dphi_t_st: 0.05707644942055724, dphi_a_st: -0.598363957794453, dphi_a_sw: -0.2857946319865443, DS: 0.00811724353120628, bias: 0.6966222871920946}
      swing_ankle: {phi_k_sw: -0.006658240544788207, phi_a_sw: -0.5353489913554864, dphi_t_st: -0.04219090969531213, dphi_a_sw: -0.538296544000675, DS: 0.3606978822125908, bias: 0.6017776126802997}

- generation: 4538
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12458287557553807
    learning_rates: {upper_body: 0.9257088564073218, inter_leg: 0.5037690698732353, stance_knee: 1.170084024842339, swing_knee: 0.49624665484998925, stance_ankle: 1.0406394481337982, swing_ankle: 1.27070881654529}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.413767954924133, phi_t_st: 0.4432030264210649, phi_il: -0.40551482718749154, phi_k_st: -0.25473384828462475, phi_k_sw: -0.37741204555903735, phi_a_st: 0.17761922166101896, phi_a_sw: 0.638377073379652, dphi_b: 2.2459448052164275, bias: 0.3580694652222263}
      inter_leg: {phi_t_st: -0.751059057658522, phi_il: -1.6634880083265613, phi_k_st: -0.4151126139240716, phi_a_st: 0.57382914579634, phi_a_sw: 0.2720286879924655, dphi_b: 0.5028478315877343, dphi_il: -0.9972113338970625, bias: 0.9547508653320644}
      stance_knee: {phi_k_st: -3.0814062638477773, dphi_k_st: -2.2664990346313147, bias: 3.1082520585258853}
      swing_knee: {phi_b: -0.3055326851972541, phi_il: 0.20264565389317876, phi_k_st: 0.15945738345777896, phi_k_sw: -0.23382447273309748, phi_a_st: -0.27807958371762764, dphi_t_st: -0.2371403743821255, dphi_il: -0.3261861753424998, dphi_k_sw: -0.5609765001316667, bias: -0.09955294952818228}
      stance_ankle: {phi_il: 0.32837940869942434, phi_k_st: 0.44459240829624436, phi_k_sw: -1.0266066629697381, phi_a_st: -2.681501135116896, phi_a_sw: 0.653242218781442, dphi_t_st: 0.6972001565695158, dphi_a_st: -0.7344213443131871, dphi_a_sw: 1.5827439659059852, DS: -0.5709600394366767, bias: 0.22974811817822505}
      swing_ankle: {phi_k_sw: -0.2095897133334798, phi_a_sw: -0.22749912267430283, dphi_t_st: 0.2793276502645705, dphi_a_sw: -0.48381161677123685, DS: -0.2813690207956318, bias: 0.06596705024339536}
    init:
      upper_body: {phi_b: -0.36984852001860097, phi_t_st: 0.20921500146399838, phi_il: -0.22409797466936027, phi_k_st: 0.020301565398590588, phi_k_sw: -0.02144088211419595, phi_a_st: -0.15228626831188316, phi_a_sw: -0.2049845568705517, dphi_b: -0.9341518190836294, bias: 0.15383336756094917}
      inter_leg: {phi_t_st: 0.13298811704647506, phi_il: 0.44491704981016444, phi_k_st: 0.09264575128269387, phi_a_st: -0.052211825520615485, phi_a_sw: 0.24736731530361744, dphi_b: 0.05834009835932861, dphi_il: -0.047981643540898254, bias: -0.17556987647483646}
      stance_knee: {phi_k_st: 0.40333069162779717, dphi_k_st: 0.317424855958862, bias: -0.0691236009206271}
      swing_knee: {phi_b: 0.21468619790282195, phi_il: 0.019566889164566188, phi_k_st: -0.128765399530191, phi_k_sw: 0.25722043779547465, phi_a_st: 0.15026236917340227, dphi_t_st: 0.0810774105282473, dphi_il: 0.020865491768963924, dphi_k_sw: -0.22090782671738393, bias: 0.22639663854070752}
      stance_ankle: {phi_il: 0.09400098778617012, phi_k_st: 0.038662452519378845, phi_k_sw: -0.0011614622569276374, phi_a_st: -0.615418139681361, phi_a_sw: 0.40356250895168816, dphi_t_st: 0.02682522109922824, dphi_a_st: -0.6233440536248367, dphi_a_sw: -0.2798463066701443, DS: 0.036106735803529584, bias: 0.6789363912147729}
      swing_ankle: {phi_k_sw: 0.011818132791335536, phi_a_sw: -0.5402239085914334, dphi_t_st: -0.08211348236735375, dphi_a_sw: -0.5129963994414302, DS: 0.32328259338728216, bias: 0.6106347418227578}

- generation: 4539
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.17149636801734927
    learning_rates: {upper_body: 0.8994429226583398, inter_leg: 0.5126376547251077, stance_knee: 1.170084024842339, swing_knee: 0.49624665484998925, stance_ankle: 1.087166766306852, swing_ankle: 1.2392526790965757}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.413767954924133, phi_t_st: 0.45306374075354783, phi_il: -0.3981905714166781, phi_k_st: -0.24608911552769938, phi_k_sw: -0.37741204555903735, phi_a_st: 0.17761922166101896, phi_a_sw: 0.6598583550171538, dphi_b: 2.245764569100378, bias: 0.3580694652222263}
      inter_leg: {phi_t_st: -0.7498090182496147, phi_il: -1.666099876345419, phi_k_st: -0.4151126139240716, phi_a_st: 0.5800900649337315, phi_a_sw: 0.2720286879924655, dphi_b: 0.48430323107176915, dphi_il: -0.9972113338970625, bias: 0.9547508653320644}
      stance_knee: {phi_k_st: -3.0814062638477773, dphi_k_st: -2.2796146336428333, bias: 3.1082520585258853}
      swing_knee: {phi_b: -0.2897748288211518, phi_il: 0.19396854236958755, phi_k_st: 0.15945738345777896, phi_k_sw: -0.23382447273309748, phi_a_st: -0.28493195264426213, dphi_t_st: -0.23451616857361032, dphi_il: -0.3261861753424998, dphi_k_sw: -0.5454306841826424, bias: -0.09955294952818228}
      stance_ankle: {phi_il: 0.32837940869942434, phi_k_st: 0.4154541758495548, phi_k_sw: -1.025031543925429, phi_a_st: -2.681501135116896, phi_a_sw: 0.653242218781442, dphi_t_st: 0.6972001565695158, dphi_a_st: -0.7649878436424751, dphi_a_sw: 1.5827439659059852, DS: -0.5709600394366767, bias: 0.22974811817822505}
      swing_ankle: {phi_k_sw: -0.23098645485439334, phi_a_sw: -0.2496646472322085, dphi_t_st: 0.2757025996591797, dphi_a_sw: -0.5459600924615852, DS: -0.2813690207956318, bias: 0.06596705024339536}
    init:
      upper_body: {phi_b: -0.36984852001860097, phi_t_st: 0.1847563019245818, phi_il: -0.21916751645938073, phi_k_st: 0.03370471955138622, phi_k_sw: -0.02144088211419595, phi_a_st: -0.15228626831188316, phi_a_sw: -0.22316282795649137, dphi_b: -0.9333967565636895, bias: 0.15383336756094917}
      inter_leg: {phi_t_st: 0.11148787699925548, phi_il: 0.4474427671306379, phi_k_st: 0.09264575128269387, phi_a_st: -0.05763930831851558, phi_a_sw: 0.24736731530361744, dphi_b: 0.064584587457485, dphi_il: -0.047981643540898254, bias: -0.17556987647483646}
      stance_knee: {phi_k_st: 0.40333069162779717, dphi_k_st: 0.3026788017809951, bias: -0.0691236009206271}
      swing_knee: {phi_b: 0.21573131379424293, phi_il: 0.008165803373689873, phi_k_st: -0.128765399530191, phi_k_sw: 0.25722043779547465, phi_a_st: 0.15019500177948245, dphi_t_st: 0.07534074388270359, dphi_il: 0.020865491768963924, dphi_k_sw: -0.2125821927727053, bias: 0.22639663854070752}
      stance_ankle: {phi_il: 0.09400098778617012, phi_k_st: 0.045917836520301986, phi_k_sw: 0.001408403704411159, phi_a_st: -0.615418139681361, phi_a_sw: 0.40356250895168816, dphi_t_st: 0.02682522109922824, dphi_a_st: -0.5774468564490883, dphi_a_sw: -0.2798463066701443, DS: 0.036106735803529584, bias: 0.6789363912147729}
      swing_ankle: {phi_k_sw: -0.005021710115822928, phi_a_sw: -0.5032835057793433, dphi_t_st: -0.10814671414579369, dphi_a_sw: -0.5311495707641047, DS: 0.32328259338728216, bias: 0.6106347418227578}

- generation: 4540
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19228250227985128
    learning_rates: {upper_body: 0.9236941206657557, inter_leg: 0.5203282602219202, stance_knee: 1.170494508945539, swing_knee: 0.480466380056105, stance_ankle: 0.9865594409706455, swing_ankle: 1.287419993011944}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4083686712846417, phi_t_st: 0.44495238137777754, phi_il: -0.42871133777345954, phi_k_st: -0.26505158116838856, phi_k_sw: -0.4113513519046956, phi_a_st: 0.14848837241391874, phi_a_sw: 0.6581963114642678, dphi_b: 2.2484162889759314, bias: 0.36488423651895313}
      inter_leg: {phi_t_st: -0.7641869620402596, phi_il: -1.666284730488218, phi_k_st: -0.4081037555005569, phi_a_st: 0.580943530198735, phi_a_sw: 0.2681250731266482, dphi_b: 0.483729060989299, dphi_il: -0.9854788251764286, bias: 0.9488164071720697}
      stance_knee: {phi_k_st: -3.084305094387422, dphi_k_st: -2.3146956978171884, bias: 3.099058647134261}
      swing_knee: {phi_b: -0.2694621255379864, phi_il: 0.19496341438374606, phi_k_st: 0.1664775344159561, phi_k_sw: -0.23551499928589795, phi_a_st: -0.2773561174505397, dphi_t_st: -0.23820734066179414, dphi_il: -0.33417210466731284, dphi_k_sw: -0.5564690478795297, bias: -0.10482820273609458}
      stance_ankle: {phi_il: 0.34506910993225065, phi_k_st: 0.44890098942438816, phi_k_sw: -1.0545899460173882, phi_a_st: -2.699964798158109, phi_a_sw: 0.6073656639517253, dphi_t_st: 0.7202972319642489, dphi_a_st: -0.7378383779319173, dphi_a_sw: 1.5916413275125474, DS: -0.5538732721852245, bias: 0.22626624323071542}
      swing_ankle: {phi_k_sw: -0.19681895746151432, phi_a_sw: -0.23600040926369467, dphi_t_st: 0.2832314999265892, dphi_a_sw: -0.48447969393308565, DS: -0.2756419503061005, bias: 0.06742453659474829}
    init:
      upper_body: {phi_b: -0.37477951208220944, phi_t_st: 0.20677759647611466, phi_il: -0.27089150307998716, phi_k_st: 0.009391840887988626, phi_k_sw: -0.01683935580521403, phi_a_st: -0.13045606308846555, phi_a_sw: -0.20610397686422643, dphi_b: -0.9308926377289889, bias: 0.1483082325639016}
      inter_leg: {phi_t_st: 0.11355021758921761, phi_il: 0.44489213555573787, phi_k_st: 0.0935661183890195, phi_a_st: -0.0528810587745806, phi_a_sw: 0.23996745896400123, dphi_b: 0.05457241974738949, dphi_il: -0.02160274067613243, bias: -0.2208397440480497}
      stance_knee: {phi_k_st: 0.410404403199266, dphi_k_st: 0.33536513812109564, bias: -0.068594277294163}
      swing_knee: {phi_b: 0.23670416371480715, phi_il: 0.021283097993862167, phi_k_st: -0.12071529876718527, phi_k_sw: 0.26136670979629556, phi_a_st: 0.14811009719995244, dphi_t_st: 0.07271319491943354, dphi_il: 0.016975859906248572, dphi_k_sw: -0.19264466926034685, bias: 0.22335946953398675}
      stance_ankle: {phi_il: 0.05915581526405801, phi_k_st: 0.06081718650730699, phi_k_sw: 0.027764961377672672, phi_a_st: -0.6326045522176923, phi_a_sw: 0.38460505865624595, dphi_t_st: 0.08813982652036356, dphi_a_st: -0.6218838983823415, dphi_a_sw: -0.2945990645672275, DS: 0.002793285262184922, bias: 0.6713850749609906}
      swing_ankle: {phi_k_sw: 0.02196163272211811, phi_a_sw: -0.5330720060553749, dphi_t_st: -0.08373045594606246, dphi_a_sw: -0.506576989332912, DS: 0.35017831233952845, bias: 0.5818874835947699}

- generation: 4541
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19356139799311584
    learning_rates: {upper_body: 1.0039737411293497, inter_leg: 0.5093655622694674, stance_knee: 1.1738055651102035, swing_knee: 0.46203462343268575, stance_ankle: 0.9784388049713358, swing_ankle: 1.286806155348824}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.3960862845986213, phi_t_st: 0.44464688298461147, phi_il: -0.43798960859967506, phi_k_st: -0.26151926033590345, phi_k_sw: -0.40237339341325706, phi_a_st: 0.1753092341902141, phi_a_sw: 0.6639152086791594, dphi_b: 2.2414484218372253, bias: 0.3621544387693426}
      inter_leg: {phi_t_st: -0.7392020609625726, phi_il: -1.6741292520010054, phi_k_st: -0.4117276432655117, phi_a_st: 0.5806714486418538, phi_a_sw: 0.2596094248763509, dphi_b: 0.48838219534584865, dphi_il: -0.9936562252765861, bias: 0.9510776917722036}
      stance_knee: {phi_k_st: -3.0906019625811925, dphi_k_st: -2.3014380313281904, bias: 3.122889483275561}
      swing_knee: {phi_b: -0.27765758713653327, phi_il: 0.20728397211515917, phi_k_st: 0.15682279764863727, phi_k_sw: -0.23419987823903027, phi_a_st: -0.2769654383866867, dphi_t_st: -0.22616592634530747, dphi_il: -0.33576780275836426, dphi_k_sw: -0.5599720846672867, bias: -0.09775604633394938}
      stance_ankle: {phi_il: 0.36798504375973173, phi_k_st: 0.44824206116291365, phi_k_sw: -1.044993939203176, phi_a_st: -2.6744173586524296, phi_a_sw: 0.6240438878978313, dphi_t_st: 0.7482839099729768, dphi_a_st: -0.7610961741282245, dphi_a_sw: 1.6021196408610396, DS: -0.5381100547951523, bias: 0.23751248150973966}
      swing_ankle: {phi_k_sw: -0.19103491498625016, phi_a_sw: -0.25450208777942607, dphi_t_st: 0.28602226812114634, dphi_a_sw: -0.49051780841308523, DS: -0.28540584390090024, bias: 0.07836963871053455}
    init:
      upper_body: {phi_b: -0.3771607791874145, phi_t_st: 0.13525508968945846, phi_il: -0.2691760597028723, phi_k_st: 0.008161189395926558, phi_k_sw: -0.008151034052963363, phi_a_st: -0.15353965335989395, phi_a_sw: -0.2015877576505177, dphi_b: -0.9276823481906437, bias: 0.14821926799265972}
      inter_leg: {phi_t_st: 0.1347455375008948, phi_il: 0.4632039216596507, phi_k_st: 0.09819734833546415, phi_a_st: -0.03791599408481017, phi_a_sw: 0.2507218207138308, dphi_b: 0.07123154729184002, dphi_il: -0.039024780587004475, bias: -0.1685409498769323}
      stance_knee: {phi_k_st: 0.4178360248373462, dphi_k_st: 0.34643128378657606, bias: -0.08712712034195187}
      swing_knee: {phi_b: 0.17188007817951712, phi_il: 0.01291666555666904, phi_k_st: -0.1208044121381676, phi_k_sw: 0.2622532200558324, phi_a_st: 0.1446050664569146, dphi_t_st: 0.06784472660607767, dphi_il: 0.008831177621898056, dphi_k_sw: -0.22131502115204577, bias: 0.2226493262341956}
      stance_ankle: {phi_il: 0.06998934445357115, phi_k_st: 0.058807188857065595, phi_k_sw: 0.04050287555082263, phi_a_st: -0.6217439628684436, phi_a_sw: 0.41552311361105554, dphi_t_st: 0.03322025862959387, dphi_a_st: -0.6160901123803414, dphi_a_sw: -0.3192366966596697, DS: 0.02774154514244489, bias: 0.6739286658248446}
      swing_ankle: {phi_k_sw: -0.03299835516507556, phi_a_sw: -0.5300549899649647, dphi_t_st: -0.09561745284152788, dphi_a_sw: -0.5043725385462237, DS: 0.3565940230889762, bias: 0.5822310999145027}

- generation: 4542
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12222893325243234
    learning_rates: {upper_body: 1.0143873005849964, inter_leg: 0.5377093375892448, stance_knee: 1.1668924405199046, swing_knee: 0.4986125000431916, stance_ankle: 0.9832457780720842, swing_ankle: 1.288230947231467}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.428473551191367, phi_t_st: 0.4379924035985486, phi_il: -0.4037657369014781, phi_k_st: -0.2467887159504612, phi_k_sw: -0.4084805886829985, phi_a_st: 0.16807089989262447, phi_a_sw: 0.641580871463923, dphi_b: 2.2484368019783325, bias: 0.3351897762308443}
      inter_leg: {phi_t_st: -0.7591604029118855, phi_il: -1.6811648544556468, phi_k_st: -0.4100220143406154, phi_a_st: 0.5743985818804976, phi_a_sw: 0.26407551663993695, dphi_b: 0.4981953326430568, dphi_il: -0.9772824419514903, bias: 0.9439336619246946}
      stance_knee: {phi_k_st: -3.0809937107171756, dphi_k_st: -2.2779915809585667, bias: 3.1013472068191312}
      swing_knee: {phi_b: -0.2696630385242587, phi_il: 0.19656800212040262, phi_k_st: 0.16343937363614272, phi_k_sw: -0.23757282539094168, phi_a_st: -0.28315984022046603, dphi_t_st: -0.2436040003019503, dphi_il: -0.32759254591872683, dphi_k_sw: -0.5542978066651766, bias: -0.10573360044903321}
      stance_ankle: {phi_il: 0.36848049231611507, phi_k_st: 0.42379972333694177, phi_k_sw: -1.043094305079735, phi_a_st: -2.6875024220683894, phi_a_sw: 0.6140023233704073, dphi_t_st: 0.695050613115502, dphi_a_st: -0.7827367265591794, dphi_a_sw: 1.5779506460248731, DS: -0.5473634818697939, bias: 0.21161239075066898}
      swing_ankle: {phi_k_sw: -0.19053364103056503, phi_a_sw: -0.2390306193408824, dphi_t_st: 0.2832668685219549, dphi_a_sw: -0.4878763878032286, DS: -0.2760841950488087, bias: 0.07782067546604826}
    init:
      upper_body: {phi_b: -0.3799802912470534, phi_t_st: 0.18885649825391482, phi_il: -0.2190825949524108, phi_k_st: 0.018459689921127374, phi_k_sw: -0.0166002448569502, phi_a_st: -0.14598758025942726, phi_a_sw: -0.2040510642022292, dphi_b: -0.9230769329392704, bias: 0.17816081150892493}
      inter_leg: {phi_t_st: 0.13331372293400315, phi_il: 0.432468669221296, phi_k_st: 0.09061467545920356, phi_a_st: -0.05229846417181885, phi_a_sw: 0.21858164196728508, dphi_b: 0.044762783164283795, dphi_il: -0.06159587964597852, bias: -0.16729176640307256}
      stance_knee: {phi_k_st: 0.3959995531806801, dphi_k_st: 0.2843549203821524, bias: -0.0828640900430619}
      swing_knee: {phi_b: 0.23433878125248536, phi_il: 0.02157622877469844, phi_k_st: -0.12426161107517472, phi_k_sw: 0.27415807812497683, phi_a_st: 0.1517123786397637, dphi_t_st: 0.07571438495363653, dphi_il: 0.01938671735094302, dphi_k_sw: -0.1922592201268455, bias: 0.23358432302427995}
      stance_ankle: {phi_il: 0.05406991499553484, phi_k_st: 0.01893983764534385, phi_k_sw: 0.016521514774570565, phi_a_st: -0.6165805211204459, phi_a_sw: 0.39365309147342614, dphi_t_st: 0.08359706421483429, dphi_a_st: -0.6100024701995761, dphi_a_sw: -0.2833769206775753, DS: 0.011518432866314975, bias: 0.699046106949135}
      swing_ankle: {phi_k_sw: -0.03315048331656237, phi_a_sw: -0.4955307806037936, dphi_t_st: -0.04977076706608099, dphi_a_sw: -0.5150324080677482, DS: 0.37030085089179776, bias: 0.6442187863535306}

- generation: 4543
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1916146836609552
    learning_rates: {upper_body: 0.9021969056885667, inter_leg: 0.5047090353760235, stance_knee: 1.1628526182689207, swing_knee: 0.4762030184312385, stance_ankle: 0.966203215246223, swing_ankle: 1.2893866586914826}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4078597960583212, phi_t_st: 0.4648902951725021, phi_il: -0.4318577463292017, phi_k_st: -0.25870656036037964, phi_k_sw: -0.4114338072582855, phi_a_st: 0.1474824862888775, phi_a_sw: 0.6875392885270701, dphi_b: 2.2551876028723505, bias: 0.36347003749362977}
      inter_leg: {phi_t_st: -0.759680149599968, phi_il: -1.6660669304413935, phi_k_st: -0.42224746601577395, phi_a_st: 0.5846499734441356, phi_a_sw: 0.26488977412271536, dphi_b: 0.4955487542629832, dphi_il: -0.9959302991896855, bias: 0.9534030168956806}
      stance_knee: {phi_k_st: -3.097753453960688, dphi_k_st: -2.276946139316181, bias: 3.1062250284880957}
      swing_knee: {phi_b: -0.29460868105120175, phi_il: 0.1937408335774271, phi_k_st: 0.16975534812615792, phi_k_sw: -0.2510615106563826, phi_a_st: -0.27953993298970936, dphi_t_st: -0.22209638291949607, dphi_il: -0.3309023460142826, dphi_k_sw: -0.5388374374704282, bias: -0.09736585439280795}
      stance_ankle: {phi_il: 0.3210326933081251, phi_k_st: 0.4205298452717677, phi_k_sw: -1.0248668179134346, phi_a_st: -2.676283636283814, phi_a_sw: 0.6119473968746217, dphi_t_st: 0.6916481257236371, dphi_a_st: -0.7708135423212881, dphi_a_sw: 1.6145544712687594, DS: -0.5328578814505806, bias: 0.2076764219571814}
      swing_ankle: {phi_k_sw: -0.2140096678208059, phi_a_sw: -0.23821147174796928, dphi_t_st: 0.2932375275239898, dphi_a_sw: -0.5408065004889737, DS: -0.2858893685764293, bias: 0.07667272342940513}
    init:
      upper_body: {phi_b: -0.3805488519848477, phi_t_st: 0.18363490006691313, phi_il: -0.21001899536127222, phi_k_st: 0.02330094896235558, phi_k_sw: -0.026185099242240467, phi_a_st: -0.10370971804611868, phi_a_sw: -0.22417696496220288, dphi_b: -0.9492446915030334, bias: 0.16761951796544905}
      inter_leg: {phi_t_st: 0.12372768665316827, phi_il: 0.4452597188505256, phi_k_st: 0.09058298257395773, phi_a_st: -0.045721875231114456, phi_a_sw: 0.24367887107280117, dphi_b: 0.05903445183483314, dphi_il: -0.030475256793298842, bias: -0.16243595855200646}
      stance_knee: {phi_k_st: 0.45670689394986774, dphi_k_st: 0.301821012421148, bias: -0.10958440926433544}
      swing_knee: {phi_b: 0.21612941283992548, phi_il: 0.029619322116552903, phi_k_st: -0.12835717555821646, phi_k_sw: 0.26315304127987543, phi_a_st: 0.1542619336247737, dphi_t_st: 0.06504309725136505, dphi_il: 0.004870268066390629, dphi_k_sw: -0.21668826425337548, bias: 0.21286971725965262}
      stance_ankle: {phi_il: 0.08568693224552945, phi_k_st: 0.05185552598898001, phi_k_sw: 0.005511139336149041, phi_a_st: -0.6224048590768958, phi_a_sw: 0.39447295725428155, dphi_t_st: 0.0267993263172227, dphi_a_st: -0.5815002169943531, dphi_a_sw: -0.33683945714357394, DS: 0.007340020516498066, bias: 0.6986400585513443}
      swing_ankle: {phi_k_sw: -0.01789800004863968, phi_a_sw: -0.473196957053854, dphi_t_st: -0.11776172018974014, dphi_a_sw: -0.5349954700953357, DS: 0.34643863023874244, bias: 0.5701811708618557}

- generation: 4544
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.19899752132222098
    learning_rates: {upper_body: 1.0077848811697099, inter_leg: 0.5071938784898403, stance_knee: 1.1571355202944953, swing_knee: 0.4859386814698877, stance_ankle: 1.043593333766443, swing_ankle: 1.2931732104069122}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.46118320372957, phi_t_st: 0.4345970980155178, phi_il: -0.4290786172672836, phi_k_st: -0.25048360635794326, phi_k_sw: -0.42193443245279794, phi_a_st: 0.14422007812357804, phi_a_sw: 0.6539862602147815, dphi_b: 2.247285655298463, bias: 0.3491189220201789}
      inter_leg: {phi_t_st: -0.7636968573348902, phi_il: -1.6890383498053323, phi_k_st: -0.41167571517263496, phi_a_st: 0.5766229256213785, phi_a_sw: 0.2661862133700878, dphi_b: 0.4787730965500662, dphi_il: -0.9898638568228824, bias: 0.9486380229601156}
      stance_knee: {phi_k_st: -3.0951941655337465, dphi_k_st: -2.2924192329700603, bias: 3.116799278138157}
      swing_knee: {phi_b: -0.2759670143801371, phi_il: 0.1936338894928192, phi_k_st: 0.1659659395000009, phi_k_sw: -0.24480851022242653, phi_a_st: -0.2791008504599166, dphi_t_st: -0.2164021994367282, dphi_il: -0.3279667430767793, dphi_k_sw: -0.5345617289969569, bias: -0.1005723090750463}
      stance_ankle: {phi_il: 0.37047240562565464, phi_k_st: 0.4479603783896104, phi_k_sw: -1.019959181995664, phi_a_st: -2.690102076149878, phi_a_sw: 0.5986205591295836, dphi_t_st: 0.7031434841434097, dphi_a_st: -0.7450507443846013, dphi_a_sw: 1.616834196548314, DS: -0.5718961075994277, bias: 0.22084230280909167}
      swing_ankle: {phi_k_sw: -0.2390785517977364, phi_a_sw: -0.23044819565066382, dphi_t_st: 0.29257808671460717, dphi_a_sw: -0.4832399164255082, DS: -0.27124345931245625, bias: 0.0682415158907073}
    init:
      upper_body: {phi_b: -0.36408469346057115, phi_t_st: 0.12100750797616398, phi_il: -0.20361885877248545, phi_k_st: 0.029835643932956936, phi_k_sw: -0.009836323248289435, phi_a_st: -0.09969899216047011, phi_a_sw: -0.19576428305761132, dphi_b: -0.9552277643868277, bias: 0.147113929072806}
      inter_leg: {phi_t_st: 0.13631966422369407, phi_il: 0.43656895745978175, phi_k_st: 0.09497861264543284, phi_a_st: -0.01513879739241589, phi_a_sw: 0.22895875442029728, dphi_b: 0.06753761244247211, dphi_il: -0.03520780099298782, bias: -0.1699275996424578}
      stance_knee: {phi_k_st: 0.47308264266551486, dphi_k_st: 0.30540770507760545, bias: -0.08600598846483867}
      swing_knee: {phi_b: 0.1732832485726103, phi_il: 0.027795681338066223, phi_k_st: -0.16596873473016668, phi_k_sw: 0.2682729491697287, phi_a_st: 0.14800438269452548, dphi_t_st: 0.05939260426682204, dphi_il: 0.004916823067336557, dphi_k_sw: -0.2158230300988747, bias: 0.2191300272557848}
      stance_ankle: {phi_il: 0.07311576562091573, phi_k_st: 0.05237818694381235, phi_k_sw: -0.0050966586748794, phi_a_st: -0.62384236341297, phi_a_sw: 0.3898318848150222, dphi_t_st: 0.03470188628429354, dphi_a_st: -0.6108707932207467, dphi_a_sw: -0.333199559532961, DS: -0.005516060402301598, bias: 0.6219817982084155}
      swing_ankle: {phi_k_sw: 0.00839082395472391, phi_a_sw: -0.49471109178885, dphi_t_st: -0.08297559500073136, dphi_a_sw: -0.5068316797763214, DS: 0.34196783019230964, bias: 0.5847580047741094}

- generation: 4545
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1067366499272459
    learning_rates: {upper_body: 0.8990825996012077, inter_leg: 0.5081574702471414, stance_knee: 1.1582535142864951, swing_knee: 0.4675269000707882, stance_ankle: 0.9713218301914679, swing_ankle: 1.2742657881298498}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4021459048300926, phi_t_st: 0.4406119625628002, phi_il: -0.44121826254394164, phi_k_st: -0.25982659683025255, phi_k_sw: -0.4104517661639174, phi_a_st: 0.1407378908570207, phi_a_sw: 0.698192117166676, dphi_b: 2.2443798690427843, bias: 0.3597385652271376}
      inter_leg: {phi_t_st: -0.7588286659967658, phi_il: -1.6644968547250996, phi_k_st: -0.41888055798099755, phi_a_st: 0.5770107021396326, phi_a_sw: 0.2550586057743391, dphi_b: 0.4924984534769294, dphi_il: -0.9997568102359666, bias: 0.9529979378075479}
      stance_knee: {phi_k_st: -3.077346838522193, dphi_k_st: -2.2814678106858284, bias: 3.1193102996850355}
      swing_knee: {phi_b: -0.2693756536241538, phi_il: 0.1949009924821796, phi_k_st: 0.17377495595647877, phi_k_sw: -0.25270603397244706, phi_a_st: -0.2794402740448571, dphi_t_st: -0.21923743250550112, dphi_il: -0.3316710251942973, dphi_k_sw: -0.5539362592513954, bias: -0.09572905549196194}
      stance_ankle: {phi_il: 0.31924452424308103, phi_k_st: 0.41157308141186244, phi_k_sw: -1.0332661355934838, phi_a_st: -2.6902371082564236, phi_a_sw: 0.6161924380080885, dphi_t_st: 0.698435630855115, dphi_a_st: -0.7774216147529576, dphi_a_sw: 1.6174787143977902, DS: -0.5352388421346689, bias: 0.205516515105437}
      swing_ankle: {phi_k_sw: -0.20024411294579153, phi_a_sw: -0.2328012408569662, dphi_t_st: 0.2956880619209516, dphi_a_sw: -0.533356304771135, DS: -0.28355832840945794, bias: 0.08916839840998238}
    init:
      upper_body: {phi_b: -0.385556555518066, phi_t_st: 0.19379242980610867, phi_il: -0.21375436933929493, phi_k_st: 0.03293395959632178, phi_k_sw: -0.02121451809500284, phi_a_st: -0.10761526469462737, phi_a_sw: -0.22677601878665174, dphi_b: -0.9402477676697535, bias: 0.13010279634216285}
      inter_leg: {phi_t_st: 0.12717686368536923, phi_il: 0.45342036889420895, phi_k_st: 0.08394079896735798, phi_a_st: -0.05030764949824061, phi_a_sw: 0.24809627409464194, dphi_b: 0.05118923954260104, dphi_il: -0.032155123754691387, bias: -0.16033238318601384}
      stance_knee: {phi_k_st: 0.3996359048926568, dphi_k_st: 0.3031116605104014, bias: -0.09075793883167116}
      swing_knee: {phi_b: 0.16237928595804965, phi_il: 0.0349669957423713, phi_k_st: -0.12980313774589367, phi_k_sw: 0.2668941765277741, phi_a_st: 0.1521412439556188, dphi_t_st: 0.06557811134999954, dphi_il: 0.009627628972026181, dphi_k_sw: -0.19559313355396163, bias: 0.21333868289704583}
      stance_ankle: {phi_il: 0.08080726081654255, phi_k_st: 0.06374982331456568, phi_k_sw: 0.05148873553699946, phi_a_st: -0.5760206487505695, phi_a_sw: 0.375715478980671, dphi_t_st: 0.02947721678890183, dphi_a_st: -0.5750335949027252, dphi_a_sw: -0.3427931285193398, DS: 0.005897292073743627, bias: 0.7027835934236826}
      swing_ankle: {phi_k_sw: -0.026066083522190482, phi_a_sw: -0.4909756974610807, dphi_t_st: -0.11922360611209452, dphi_a_sw: -0.539249458536038, DS: 0.35385689735717596, bias: 0.5774097940297774}

- generation: 4546
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09489829155537773
    learning_rates: {upper_body: 1.0228048377555399, inter_leg: 0.535977656885466, stance_knee: 1.1563132057219494, swing_knee: 0.4795095364015459, stance_ankle: 0.9646449212772406, swing_ankle: 1.279810576992084}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4564404650727543, phi_t_st: 0.43952424766169595, phi_il: -0.3900847662739284, phi_k_st: -0.21624655865280762, phi_k_sw: -0.4267211315695126, phi_a_st: 0.1451639615985192, phi_a_sw: 0.6679195280161763, dphi_b: 2.2487086274521886, bias: 0.3426049023599738}
      inter_leg: {phi_t_st: -0.749443847556051, phi_il: -1.6874058059598709, phi_k_st: -0.4123948285787357, phi_a_st: 0.5947528965262061, phi_a_sw: 0.2634153396944943, dphi_b: 0.4765121755224256, dphi_il: -0.9933312063980353, bias: 0.9527194879329922}
      stance_knee: {phi_k_st: -3.0800554581990394, dphi_k_st: -2.310912856744998, bias: 3.103532274006185}
      swing_knee: {phi_b: -0.26915539021141077, phi_il: 0.19905741293922485, phi_k_st: 0.16592238007907548, phi_k_sw: -0.2365571069131569, phi_a_st: -0.28749373956312757, dphi_t_st: -0.2466031719667428, dphi_il: -0.326605724075811, dphi_k_sw: -0.5465318374508824, bias: -0.09760317733608373}
      stance_ankle: {phi_il: 0.3828762716722426, phi_k_st: 0.459840574200434, phi_k_sw: -1.0413092125226808, phi_a_st: -2.6712049572301626, phi_a_sw: 0.6042640344467387, dphi_t_st: 0.6918917005529838, dphi_a_st: -0.7895643239197728, dphi_a_sw: 1.5867650471310129, DS: -0.5276256205364689, bias: 0.21173372892556616}
      swing_ankle: {phi_k_sw: -0.21192048382744588, phi_a_sw: -0.23142641134198788, dphi_t_st: 0.2747864153849662, dphi_a_sw: -0.48427573257448686, DS: -0.26418432034051975, bias: 0.07835663766109341}
    init:
      upper_body: {phi_b: -0.3691751515594878, phi_t_st: 0.19147966778331513, phi_il: -0.22346423992875958, phi_k_st: 0.027414254471696313, phi_k_sw: -0.04048616733831742, phi_a_st: -0.12640538652987846, phi_a_sw: -0.21311096933772017, dphi_b: -0.9215409928378756, bias: 0.16857366395380344}
      inter_leg: {phi_t_st: 0.13030453860314356, phi_il: 0.4626056405426466, phi_k_st: 0.097127945277483, phi_a_st: -0.017307215868523664, phi_a_sw: 0.23046302490605766, dphi_b: 0.07545078015204798, dphi_il: -0.026654029465755655, bias: -0.17105164239329057}
      stance_knee: {phi_k_st: 0.44671076688200817, dphi_k_st: 0.3073604254555327, bias: -0.08207041701686699}
      swing_knee: {phi_b: 0.23441235217810621, phi_il: 0.028623145404315875, phi_k_st: -0.12792718825258975, phi_k_sw: 0.27394251633129707, phi_a_st: 0.15268924987322424, dphi_t_st: 0.07326280840450804, dphi_il: -0.009647250896789066, dphi_k_sw: -0.2228435370268735, bias: 0.2157006187816203}
      stance_ankle: {phi_il: 0.06133279633293122, phi_k_st: 0.039225950074087204, phi_k_sw: 0.04074776066829843, phi_a_st: -0.6444877755515815, phi_a_sw: 0.40312296431204686, dphi_t_st: 0.09456862785347762, dphi_a_st: -0.616313225308109, dphi_a_sw: -0.3067210362436373, DS: 0.013712157846922835, bias: 0.6966247533762883}
      swing_ankle: {phi_k_sw: 0.032392539097629056, phi_a_sw: -0.4785287386360877, dphi_t_st: -0.05787314448108161, dphi_a_sw: -0.5025864370074469, DS: 0.3370920186919683, bias: 0.6396207241704233}

- generation: 4547
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.160499799451928
    learning_rates: {upper_body: 0.9002359296300988, inter_leg: 0.5468561427108811, stance_knee: 1.1084256134806907, swing_knee: 0.4820963594299728, stance_ankle: 0.9629560795811559, swing_ankle: 1.2620437201673333}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.407820895755191, phi_t_st: 0.44164412987395396, phi_il: -0.4321161395818894, phi_k_st: -0.2726839168273279, phi_k_sw: -0.41957249453380546, phi_a_st: 0.13998373095016278, phi_a_sw: 0.6983741653654953, dphi_b: 2.2145253980263795, bias: 0.36465704068996635}
      inter_leg: {phi_t_st: -0.7618100470643515, phi_il: -1.6752323199523624, phi_k_st: -0.4204550236114043, phi_a_st: 0.5849468661025738, phi_a_sw: 0.2600508139326677, dphi_b: 0.4932189705324338, dphi_il: -0.9956371863594051, bias: 0.9570776910189339}
      stance_knee: {phi_k_st: -3.077473212443058, dphi_k_st: -2.2647223841816153, bias: 3.098820420549589}
      swing_knee: {phi_b: -0.2759526771270652, phi_il: 0.20032920271432703, phi_k_st: 0.1597908057162489, phi_k_sw: -0.24586468279762236, phi_a_st: -0.2793423628647944, dphi_t_st: -0.2197194912672844, dphi_il: -0.33147519012161597, dphi_k_sw: -0.5367043200167794, bias: -0.0954039816456888}
      stance_ankle: {phi_il: 0.31355053661106574, phi_k_st: 0.4386607275014688, phi_k_sw: -1.044762735579725, phi_a_st: -2.678704805902511, phi_a_sw: 0.6107121877456456, dphi_t_st: 0.6813706924920366, dphi_a_st: -0.7753132387055147, dphi_a_sw: 1.60112446830305, DS: -0.55212019193032, bias: 0.22520115479493835}
      swing_ankle: {phi_k_sw: -0.20812679778406726, phi_a_sw: -0.23602770943286522, dphi_t_st: 0.277293483992161, dphi_a_sw: -0.4909073592296302, DS: -0.2748434714581404, bias: 0.08401319035987069}
    init:
      upper_body: {phi_b: -0.3861466972614021, phi_t_st: 0.19880923124959055, phi_il: -0.2219866061417924, phi_k_st: 0.003680833779881485, phi_k_sw: -0.010243892741507568, phi_a_st: -0.12330434782359646, phi_a_sw: -0.23043805146609778, dphi_b: -0.9261538500177439, bias: 0.17794234574055082}
      inter_leg: {phi_t_st: 0.12511331854768998, phi_il: 0.4547154756275128, phi_k_st: 0.09262390971508616, phi_a_st: -0.020608571295349185, phi_a_sw: 0.21861754802370675, dphi_b: 0.05213562129270408, dphi_il: -0.057919429489401174, bias: -0.1732136712909445}
      stance_knee: {phi_k_st: 0.3887774447216238, dphi_k_st: 0.2791177432701085, bias: -0.08361544744669717}
      swing_knee: {phi_b: 0.17546931690824163, phi_il: 0.021297025881647225, phi_k_st: -0.15713437602309352, phi_k_sw: 0.25594115565733233, phi_a_st: 0.1400387887420623, dphi_t_st: 0.06843558171939959, dphi_il: -0.013570912537233169, dphi_k_sw: -0.21014442205336473, bias: 0.2215087953386748}
      stance_ankle: {phi_il: 0.08138320546445042, phi_k_st: -0.00526166421410821, phi_k_sw: 0.043841408195170045, phi_a_st: -0.5687793962277496, phi_a_sw: 0.38367121200467574, dphi_t_st: 0.025839117783778204, dphi_a_st: -0.6135675982662523, dphi_a_sw: -0.30928737011783597, DS: -0.002813535313778723, bias: 0.7031234449714169}
      swing_ankle: {phi_k_sw: 0.021404718913557996, phi_a_sw: -0.4852529917801189, dphi_t_st: -0.06909197853200964, dphi_a_sw: -0.5000253411302735, DS: 0.3539290121094822, bias: 0.6063929846348625}

- generation: 4548
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14176798414292965
    learning_rates: {upper_body: 0.9090738278634304, inter_leg: 0.5413353023630495, stance_knee: 1.144163153930891, swing_knee: 0.47475653996381456, stance_ankle: 0.949332669210297, swing_ankle: 1.3164083369631459}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4602548150159518, phi_t_st: 0.46148169526961424, phi_il: -0.4367633741633224, phi_k_st: -0.24919291280224742, phi_k_sw: -0.4238434799212916, phi_a_st: 0.13927358140145898, phi_a_sw: 0.6683988896911559, dphi_b: 2.2202420480131155, bias: 0.364729995139776}
      inter_leg: {phi_t_st: -0.7661135083387984, phi_il: -1.6826730178119935, phi_k_st: -0.4205830220290194, phi_a_st: 0.5846980869448225, phi_a_sw: 0.25605974621505934, dphi_b: 0.485544240538705, dphi_il: -0.9931474940784799, bias: 0.9405018019039281}
      stance_knee: {phi_k_st: -3.0994702098038758, dphi_k_st: -2.3248589648151454, bias: 3.120219811333049}
      swing_knee: {phi_b: -0.2882391124808653, phi_il: 0.19514668444459513, phi_k_st: 0.16108173795704356, phi_k_sw: -0.24428992737558802, phi_a_st: -0.281614560578631, dphi_t_st: -0.2150812597738019, dphi_il: -0.3281414165455875, dphi_k_sw: -0.534081076814801, bias: -0.09704940567199509}
      stance_ankle: {phi_il: 0.35929724030091803, phi_k_st: 0.4488460863894506, phi_k_sw: -1.0426648962793816, phi_a_st: -2.693851729342758, phi_a_sw: 0.6097991644990673, dphi_t_st: 0.6998340934922958, dphi_a_st: -0.7640220021530354, dphi_a_sw: 1.5797894276375497, DS: -0.5381530510482152, bias: 0.20086835327830113}
      swing_ankle: {phi_k_sw: -0.17966095674698385, phi_a_sw: -0.23921902220594468, dphi_t_st: 0.2556967334012186, dphi_a_sw: -0.48586170390599864, DS: -0.27136650041433763, bias: 0.08154589842882902}
    init:
      upper_body: {phi_b: -0.3809870889909932, phi_t_st: 0.19641729706052022, phi_il: -0.20933177404270087, phi_k_st: 0.025889725471483802, phi_k_sw: -0.03857849694675981, phi_a_st: -0.1326424004432848, phi_a_sw: -0.2345037021471497, dphi_b: -0.9238539996641391, bias: 0.17994228529420814}
      inter_leg: {phi_t_st: 0.12420376193024553, phi_il: 0.45836048060899565, phi_k_st: 0.09740084442256229, phi_a_st: -0.025696919415016707, phi_a_sw: 0.21361964756549665, dphi_b: 0.057751545864483375, dphi_il: -0.036473431376827244, bias: -0.16864011503048845}
      stance_knee: {phi_k_st: 0.4541956568323502, dphi_k_st: 0.31052342972775737, bias: -0.07997617237349287}
      swing_knee: {phi_b: 0.17529977210265124, phi_il: 0.032732917933238646, phi_k_st: -0.13334515604470365, phi_k_sw: 0.2534964963336037, phi_a_st: 0.13953638292904597, dphi_t_st: 0.06552174788284611, dphi_il: -0.011316076916066405, dphi_k_sw: -0.20622849542079588, bias: 0.2254693805029524}
      stance_ankle: {phi_il: 0.056629101425890456, phi_k_st: -0.004073334385714601, phi_k_sw: 0.05702412394676928, phi_a_st: -0.5723380178430263, phi_a_sw: 0.38637569173749514, dphi_t_st: 0.014231007685021016, dphi_a_st: -0.6155808405607452, dphi_a_sw: -0.29984821283223934, DS: 0.01290926055652609, bias: 0.6610824732571104}
      swing_ankle: {phi_k_sw: -0.0839083959204795, phi_a_sw: -0.4855323121376399, dphi_t_st: -0.05357196704037383, dphi_a_sw: -0.5029282646663816, DS: 0.36613393829575475, bias: 0.6332544601734588}

- generation: 4549
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14176798414292965
    learning_rates: {upper_body: 0.9062568904844467, inter_leg: 0.49802904047072555, stance_knee: 1.1688518535847296, swing_knee: 0.47475653996381456, stance_ankle: 0.949332669210297, swing_ankle: 1.3125782628470608}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4478378868213826, phi_t_st: 0.4348675012892993, phi_il: -0.4351389771630545, phi_k_st: -0.234265592266642, phi_k_sw: -0.4238434799212916, phi_a_st: 0.14409372582784183, phi_a_sw: 0.6683988896911559, dphi_b: 2.230083375253653, bias: 0.3559007500926792}
      inter_leg: {phi_t_st: -0.7617255205748829, phi_il: -1.6846940546287716, phi_k_st: -0.4152166176057978, phi_a_st: 0.5889046768843396, phi_a_sw: 0.25475997790362176, dphi_b: 0.485544240538705, dphi_il: -0.997018913122876, bias: 0.9430573527051489}
      stance_knee: {phi_k_st: -3.0941123950614178, dphi_k_st: -2.3005784640465334, bias: 3.120219811333049}
      swing_knee: {phi_b: -0.28095355396935645, phi_il: 0.19514668444459513, phi_k_st: 0.16108173795704356, phi_k_sw: -0.24275496725360765, phi_a_st: -0.281614560578631, dphi_t_st: -0.2150812597738019, dphi_il: -0.3281414165455875, dphi_k_sw: -0.534081076814801, bias: -0.10029890097807538}
      stance_ankle: {phi_il: 0.35929724030091803, phi_k_st: 0.4488460863894506, phi_k_sw: -1.0411332614118407, phi_a_st: -2.693851729342758, phi_a_sw: 0.6177838621064594, dphi_t_st: 0.7133322831467674, dphi_a_st: -0.7640220021530354, dphi_a_sw: 1.5814663068445085, DS: -0.5751050888779193, bias: 0.20086835327830113}
      swing_ankle: {phi_k_sw: -0.17966095674698385, phi_a_sw: -0.23921902220594468, dphi_t_st: 0.2803903395873933, dphi_a_sw: -0.48586170390599864, DS: -0.2847950999868978, bias: 0.08095711075261354}
    init:
      upper_body: {phi_b: -0.37520039804926497, phi_t_st: 0.13033474535411657, phi_il: -0.21540396672144488, phi_k_st: 0.01856413460438939, phi_k_sw: -0.03857849694675981, phi_a_st: -0.10313981058284798, phi_a_sw: -0.2345037021471497, dphi_b: -0.9293293232427475, bias: 0.15284241687527236}
      inter_leg: {phi_t_st: 0.12805466982433383, phi_il: 0.4603402879054752, phi_k_st: 0.09831604803647125, phi_a_st: -0.01753890079743862, phi_a_sw: 0.2313592883860735, dphi_b: 0.057751545864483375, dphi_il: -0.033178251846795744, bias: -0.1733841273472897}
      stance_knee: {phi_k_st: 0.456537285007294, dphi_k_st: 0.2808021515114331, bias: -0.07997617237349287}
      swing_knee: {phi_b: 0.16920822737195484, phi_il: 0.032732917933238646, phi_k_st: -0.13334515604470365, phi_k_sw: 0.2514547020457034, phi_a_st: 0.13953638292904597, dphi_t_st: 0.06552174788284611, dphi_il: -0.011316076916066405, dphi_k_sw: -0.20622849542079588, bias: 0.22683396647100496}
      stance_ankle: {phi_il: 0.056629101425890456, phi_k_st: -0.004073334385714601, phi_k_sw: 0.05109271527452994, phi_a_st: -0.5723380178430263, phi_a_sw: 0.37019882554077593, dphi_t_st: 0.023483172333635196, dphi_a_st: -0.6155808405607452, dphi_a_sw: -0.3105254378823014, DS: -0.012446558841522074, bias: 0.6610824732571104}
      swing_ankle: {phi_k_sw: -0.0839083959204795, phi_a_sw: -0.4855323121376399, dphi_t_st: -0.06991275138570935, dphi_a_sw: -0.5029282646663816, DS: 0.34418849069514984, bias: 0.5879657360288376}

- generation: 4550
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14544641181238482
    learning_rates: {upper_body: 1.0310517215110966, inter_leg: 0.5618544563727161, stance_knee: 1.1606908270129848, swing_knee: 0.4805689396799034, stance_ankle: 0.9832629701166137, swing_ankle: 1.2982557050868373}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.429464780402372, phi_t_st: 0.43603551310817557, phi_il: -0.3988255111546757, phi_k_st: -0.23846656195426166, phi_k_sw: -0.41885854882466, phi_a_st: 0.15292037357443575, phi_a_sw: 0.6798596331679022, dphi_b: 2.2364221731307516, bias: 0.3416074321998991}
      inter_leg: {phi_t_st: -0.7665695218154103, phi_il: -1.6838883216471527, phi_k_st: -0.4056390215057182, phi_a_st: 0.5966142800744647, phi_a_sw: 0.2659101183911968, dphi_b: 0.4902363446815043, dphi_il: -0.9827171191724775, bias: 0.9435610362005561}
      stance_knee: {phi_k_st: -3.0880144451079117, dphi_k_st: -2.273225774524096, bias: 3.1318389299571794}
      swing_knee: {phi_b: -0.27806065964540316, phi_il: 0.1922692810851078, phi_k_st: 0.1650906428236676, phi_k_sw: -0.2503315134285423, phi_a_st: -0.28067234505269334, dphi_t_st: -0.22302469009640982, dphi_il: -0.3339959929374821, dphi_k_sw: -0.5389067922913933, bias: -0.10516009311927083}
      stance_ankle: {phi_il: 0.38008274564651845, phi_k_st: 0.4327979984213105, phi_k_sw: -1.0287188642718588, phi_a_st: -2.667527521424997, phi_a_sw: 0.5982108894718372, dphi_t_st: 0.6926755306192786, dphi_a_st: -0.7644856671780481, dphi_a_sw: 1.6036504409077008, DS: -0.5543609972495858, bias: 0.2146664068057966}
      swing_ankle: {phi_k_sw: -0.19939065991662314, phi_a_sw: -0.22232671334041434, dphi_t_st: 0.30127165737701134, dphi_a_sw: -0.4923465380128739, DS: -0.26766013075431516, bias: 0.089697520537632}
    init:
      upper_body: {phi_b: -0.38011801435128517, phi_t_st: 0.18156736348826033, phi_il: -0.2269710773054801, phi_k_st: 0.03403906677391071, phi_k_sw: -0.04907288943383745, phi_a_st: -0.14080198698240542, phi_a_sw: -0.23035741539298418, dphi_b: -0.9438354023342179, bias: 0.16331934380461083}
      inter_leg: {phi_t_st: 0.11966423665162527, phi_il: 0.42769268209126415, phi_k_st: 0.08974953125903694, phi_a_st: -0.014724535234559537, phi_a_sw: 0.22988980540551954, dphi_b: 0.06219081581086001, dphi_il: -0.05445958387875283, bias: -0.17212438776197164}
      stance_knee: {phi_k_st: 0.4013112745265751, dphi_k_st: 0.262346831794704, bias: -0.06704196540276246}
      swing_knee: {phi_b: 0.2345786921451022, phi_il: 0.02877548890543232, phi_k_st: -0.13051241838376357, phi_k_sw: 0.2626544829992065, phi_a_st: 0.14861942147404592, dphi_t_st: 0.06391055192965904, dphi_il: 0.007776276244667588, dphi_k_sw: -0.20676252530104333, bias: 0.2205492335619054}
      stance_ankle: {phi_il: 0.046471603265942144, phi_k_st: 0.04153217984674132, phi_k_sw: 0.041962766360113174, phi_a_st: -0.6287708783583537, phi_a_sw: 0.4093489086144175, dphi_t_st: 0.028016307523874896, dphi_a_st: -0.6205961836012254, dphi_a_sw: -0.33690797128362593, DS: 0.013346584763329034, bias: 0.6838308332862317}
      swing_ankle: {phi_k_sw: -0.0017094370737151861, phi_a_sw: -0.4985921205886313, dphi_t_st: -0.11040567331343239, dphi_a_sw: -0.5078585911280948, DS: 0.3233290819147225, bias: 0.5835864556149359}

- generation: 4551
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.12117585162010182
    learning_rates: {upper_body: 0.906092476522784, inter_leg: 0.548959327061222, stance_knee: 1.1616365413425573, swing_knee: 0.4656132295847152, stance_ankle: 0.9732585408410863, swing_ankle: 1.257329227559873}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.428349422465837, phi_t_st: 0.4414230523851257, phi_il: -0.44177178066003, phi_k_st: -0.23311892937104156, phi_k_sw: -0.4242196331797996, phi_a_st: 0.13983973588875687, phi_a_sw: 0.6983068579263757, dphi_b: 2.2337151848561607, bias: 0.3668240351661132}
      inter_leg: {phi_t_st: -0.766150816839466, phi_il: -1.6865711360334354, phi_k_st: -0.4151734681494039, phi_a_st: 0.5891605837780313, phi_a_sw: 0.2633472442718653, dphi_b: 0.48926940100291566, dphi_il: -0.9920266364688564, bias: 0.958354424698398}
      stance_knee: {phi_k_st: -3.0763767482345066, dphi_k_st: -2.266179109854808, bias: 3.105846715139212}
      swing_knee: {phi_b: -0.2767645675054199, phi_il: 0.1980407380364674, phi_k_st: 0.1670659129538278, phi_k_sw: -0.2466582064054861, phi_a_st: -0.2865234641776472, dphi_t_st: -0.2188733967785365, dphi_il: -0.32511500158859696, dphi_k_sw: -0.5439305837129518, bias: -0.09435271858698001}
      stance_ankle: {phi_il: 0.31965794714314116, phi_k_st: 0.45165366777550253, phi_k_sw: -1.041378117171873, phi_a_st: -2.6662050494642364, phi_a_sw: 0.618559032403731, dphi_t_st: 0.6914350344442333, dphi_a_st: -0.7725003462482078, dphi_a_sw: 1.5983716534302712, DS: -0.5560298245246579, bias: 0.21833611376681583}
      swing_ankle: {phi_k_sw: -0.21587757595263393, phi_a_sw: -0.23874919005576997, dphi_t_st: 0.3009689404401142, dphi_a_sw: -0.48979237469419545, DS: -0.28205064741646757, bias: 0.07145920717009709}
    init:
      upper_body: {phi_b: -0.39110179746605783, phi_t_st: 0.18299318286495042, phi_il: -0.21128320498559233, phi_k_st: 0.042482138168259256, phi_k_sw: -0.017891036657651255, phi_a_st: -0.128809917822565, phi_a_sw: -0.23796834003840597, dphi_b: -0.916196410771876, bias: 0.18064184234135905}
      inter_leg: {phi_t_st: 0.12772674034142908, phi_il: 0.46723741937509516, phi_k_st: 0.09068611925791832, phi_a_st: -0.019760127219842438, phi_a_sw: 0.2481854550052771, dphi_b: 0.06914965677801876, dphi_il: -0.029787529132019683, bias: -0.1678281271292597}
      stance_knee: {phi_k_st: 0.40298680467252085, dphi_k_st: 0.2571001575436029, bias: -0.07057572022633236}
      swing_knee: {phi_b: 0.24142035930248623, phi_il: 0.02744122685127026, phi_k_st: -0.12635469150265383, phi_k_sw: 0.2500798557000509, phi_a_st: 0.1461888691571144, dphi_t_st: 0.06936046043458452, dphi_il: -0.013039018906547512, dphi_k_sw: -0.20889793320020292, bias: 0.2161838873998991}
      stance_ankle: {phi_il: 0.09175087736516557, phi_k_st: 0.03342276963178237, phi_k_sw: 0.057555443079705115, phi_a_st: -0.640928369044376, phi_a_sw: 0.3859866699379488, dphi_t_st: 0.04824646254756814, dphi_a_st: -0.6119577786843126, dphi_a_sw: -0.31194838737726494, DS: 0.02018784065799461, bias: 0.6802264288688965}
      swing_ankle: {phi_k_sw: 0.026071604416626426, phi_a_sw: -0.49747488950979674, dphi_t_st: -0.07032728172019745, dphi_a_sw: -0.500495876090131, DS: 0.3134537065166633, bias: 0.5903985662956033}

- generation: 4552
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.15960195762814752
    learning_rates: {upper_body: 0.9097015560261184, inter_leg: 0.5728410353978588, stance_knee: 1.1480727573344007, swing_knee: 0.5088225601787072, stance_ankle: 0.9621932237631486, swing_ankle: 1.320678650306811}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4323150493182808, phi_t_st: 0.4337951962387806, phi_il: -0.44415646384558277, phi_k_st: -0.24711722821794202, phi_k_sw: -0.4020135061583756, phi_a_st: 0.2178253543614784, phi_a_sw: 0.6986771969746278, dphi_b: 2.245237811643453, bias: 0.3372779081473977}
      inter_leg: {phi_t_st: -0.7599848696929198, phi_il: -1.6923692130233856, phi_k_st: -0.4040509227181546, phi_a_st: 0.5946219144356545, phi_a_sw: 0.2753192209049538, dphi_b: 0.4942022006331845, dphi_il: -0.9778730580568653, bias: 0.946768749755869}
      stance_knee: {phi_k_st: -3.1115511846789725, dphi_k_st: -2.247625374722017, bias: 3.104726900399163}
      swing_knee: {phi_b: -0.27652471188508276, phi_il: 0.1987558584757444, phi_k_st: 0.17971700982177058, phi_k_sw: -0.2577024382710697, phi_a_st: -0.2810464034400459, dphi_t_st: -0.23038861268775557, dphi_il: -0.3343732610038521, dphi_k_sw: -0.5339202544186495, bias: -0.10823404503937291}
      stance_ankle: {phi_il: 0.29545985633818306, phi_k_st: 0.400323705694741, phi_k_sw: -1.037942541718495, phi_a_st: -2.673247392695254, phi_a_sw: 0.6196873728057316, dphi_t_st: 0.6945630201158627, dphi_a_st: -0.7967012986537805, dphi_a_sw: 1.6051860916148417, DS: -0.5656558219524127, bias: 0.21978232368097483}
      swing_ankle: {phi_k_sw: -0.2009765983280403, phi_a_sw: -0.2374222890469179, dphi_t_st: 0.2923017625079177, dphi_a_sw: -0.47777099510222165, DS: -0.2545538132512427, bias: 0.07383338962319012}
    init:
      upper_body: {phi_b: -0.3470651286372579, phi_t_st: 0.17474661801596122, phi_il: -0.22437209907970526, phi_k_st: 0.032423772084844024, phi_k_sw: -0.043239764709425914, phi_a_st: -0.1983484512374515, phi_a_sw: -0.2361781113183061, dphi_b: -0.9229447940275928, bias: 0.17386681474393825}
      inter_leg: {phi_t_st: 0.1162593004472906, phi_il: 0.44281562209710706, phi_k_st: 0.0901103617112479, phi_a_st: -0.022202194513057653, phi_a_sw: 0.22254949363508297, dphi_b: 0.06720909702662314, dphi_il: -0.06554622940300601, bias: -0.17615525219169934}
      stance_knee: {phi_k_st: 0.4439815720665176, dphi_k_st: 0.2597816796966016, bias: -0.06265835246184132}
      swing_knee: {phi_b: 0.23767323266089552, phi_il: 0.004490003956422956, phi_k_st: -0.11492896518278281, phi_k_sw: 0.26053708955318994, phi_a_st: 0.1453621796250556, dphi_t_st: 0.07424040249436105, dphi_il: 0.007223412655900132, dphi_k_sw: -0.21388680127908183, bias: 0.21256914155369397}
      stance_ankle: {phi_il: 0.07012450341322038, phi_k_st: 0.06425373916585701, phi_k_sw: -0.017868857801661017, phi_a_st: -0.629795930557138, phi_a_sw: 0.42980919355968494, dphi_t_st: 0.051930537579621246, dphi_a_st: -0.5804895274321377, dphi_a_sw: -0.3341025217574104, DS: 0.013242982253003698, bias: 0.6891975458448617}
      swing_ankle: {phi_k_sw: 0.03765678149870071, phi_a_sw: -0.5055294484665177, dphi_t_st: -0.09160849267366615, dphi_a_sw: -0.5197295495510447, DS: 0.3409013755500897, bias: 0.5374280436163273}

- generation: 4553
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.159155612625259
    learning_rates: {upper_body: 1.0305017018381994, inter_leg: 0.5600908686382308, stance_knee: 1.1665217698017605, swing_knee: 0.4840278589610743, stance_ankle: 0.981184191575729, swing_ankle: 1.2963505158829864}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.433274315823909, phi_t_st: 0.4322416349930825, phi_il: -0.3983334439997471, phi_k_st: -0.23753861038482066, phi_k_sw: -0.4170797163625224, phi_a_st: 0.15385074159651543, phi_a_sw: 0.6945403331638614, dphi_b: 2.1946250717276543, bias: 0.3379386629600213}
      inter_leg: {phi_t_st: -0.7666775252497954, phi_il: -1.68415488935165, phi_k_st: -0.4074341648970289, phi_a_st: 0.5933075806526441, phi_a_sw: 0.2627314913900685, dphi_b: 0.48700722407271924, dphi_il: -0.9852432762587656, bias: 0.943842461965445}
      stance_knee: {phi_k_st: -3.090458455822991, dphi_k_st: -2.275929953277154, bias: 3.1314151050112087}
      swing_knee: {phi_b: -0.2739272312704826, phi_il: 0.19928136542599495, phi_k_st: 0.1655103663270515, phi_k_sw: -0.25230816493976127, phi_a_st: -0.2788483553874276, dphi_t_st: -0.22578427523796593, dphi_il: -0.33156579140614456, dphi_k_sw: -0.5550727969136078, bias: -0.10645856649765595}
      stance_ankle: {phi_il: 0.379441537796749, phi_k_st: 0.39840075011283355, phi_k_sw: -1.0231627923872417, phi_a_st: -2.6828321423351817, phi_a_sw: 0.6051619097112596, dphi_t_st: 0.714518687589504, dphi_a_st: -0.7616525746297831, dphi_a_sw: 1.6007273839440561, DS: -0.5632971697406586, bias: 0.21371165475744955}
      swing_ankle: {phi_k_sw: -0.20528519097891657, phi_a_sw: -0.23354580593404292, dphi_t_st: 0.29486025042152586, dphi_a_sw: -0.49539336425518316, DS: -0.29935002959687285, bias: 0.09233725175941392}
    init:
      upper_body: {phi_b: -0.379177256445746, phi_t_st: 0.17727956573874426, phi_il: -0.22176383624064674, phi_k_st: 0.034822648367757794, phi_k_sw: -0.05822800778878873, phi_a_st: -0.12736929473549224, phi_a_sw: -0.24278153102349112, dphi_b: -0.9371537889905738, bias: 0.16240828965585738}
      inter_leg: {phi_t_st: 0.1186636286343662, phi_il: 0.4330313763948696, phi_k_st: 0.09235866735023235, phi_a_st: -0.01602740626273315, phi_a_sw: 0.22712093926978869, dphi_b: 0.06475386915904582, dphi_il: -0.04971091269949318, bias: -0.17864166792566105}
      stance_knee: {phi_k_st: 0.46374407413812835, dphi_k_st: 0.2642201450532107, bias: -0.06555884900254202}
      swing_knee: {phi_b: 0.23553524349974925, phi_il: 0.024703973113314927, phi_k_st: -0.14528519117641017, phi_k_sw: 0.26341639186546295, phi_a_st: 0.14997911419899387, dphi_t_st: 0.059805781582206896, dphi_il: 0.009483963538143863, dphi_k_sw: -0.20302402915860754, bias: 0.22099657095476571}
      stance_ankle: {phi_il: 0.04093920221933979, phi_k_st: 0.07951975311213524, phi_k_sw: 0.03619712393183144, phi_a_st: -0.5766089258707542, phi_a_sw: 0.3807492032214344, dphi_t_st: 0.02015980318105971, dphi_a_st: -0.6204683775280477, dphi_a_sw: -0.33650307696729836, DS: 0.01637587611036229, bias: 0.6867499228099703}
      swing_ankle: {phi_k_sw: -0.011928362220329716, phi_a_sw: -0.4957348143726512, dphi_t_st: -0.10714764535829012, dphi_a_sw: -0.5196934962123434, DS: 0.3466297559473634, bias: 0.5831443128087993}

- generation: 4554
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.21063145500323988
    learning_rates: {upper_body: 0.9181140434195137, inter_leg: 0.5408397335711497, stance_knee: 1.135429680167563, swing_knee: 0.4893987131894659, stance_ankle: 0.9782784195567976, swing_ankle: 1.2614013849999923}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4772128185368243, phi_t_st: 0.4340341512549422, phi_il: -0.4423446167941757, phi_k_st: -0.25775963115711614, phi_k_sw: -0.43759189232532764, phi_a_st: 0.16165911185564727, phi_a_sw: 0.7037909716976163, dphi_b: 2.1966650109025228, bias: 0.3567420578968103}
      inter_leg: {phi_t_st: -0.7607435179182894, phi_il: -1.6836867547312575, phi_k_st: -0.41077679114875615, phi_a_st: 0.5956791769709133, phi_a_sw: 0.26416316828089376, dphi_b: 0.47279759563726925, dphi_il: -0.9786272488263404, bias: 0.9442605256506038}
      stance_knee: {phi_k_st: -3.085180700744287, dphi_k_st: -2.282273653519101, bias: 3.1160790466196437}
      swing_knee: {phi_b: -0.2631354398021049, phi_il: 0.19511921892669087, phi_k_st: 0.15904683928988822, phi_k_sw: -0.2342307592550823, phi_a_st: -0.283976564090216, dphi_t_st: -0.22972134687330442, dphi_il: -0.3220897527338383, dphi_k_sw: -0.5453897825236423, bias: -0.09800398669036305}
      stance_ankle: {phi_il: 0.36476217565145425, phi_k_st: 0.39916655074596125, phi_k_sw: -1.0445355819542925, phi_a_st: -2.682568834803982, phi_a_sw: 0.60552438415628, dphi_t_st: 0.7073394372386518, dphi_a_st: -0.7659874080675392, dphi_a_sw: 1.5818073016480796, DS: -0.519339722531722, bias: 0.19886340744110112}
      swing_ankle: {phi_k_sw: -0.2123801950229433, phi_a_sw: -0.24341046008192632, dphi_t_st: 0.27788906081185993, dphi_a_sw: -0.4794128078141076, DS: -0.2966939132699422, bias: 0.07628897144957007}
    init:
      upper_body: {phi_b: -0.3678566927767603, phi_t_st: 0.1698371597362234, phi_il: -0.20841500374887556, phi_k_st: 0.024648057836863822, phi_k_sw: -0.03429075068254971, phi_a_st: -0.12395198938661074, phi_a_sw: -0.24493348741686327, dphi_b: -0.9298059214262852, bias: 0.18609628210102003}
      inter_leg: {phi_t_st: 0.11511893021860502, phi_il: 0.4423959509417732, phi_k_st: 0.09193043211996549, phi_a_st: -0.01658338200780353, phi_a_sw: 0.22755452729818051, dphi_b: 0.08461034360999452, dphi_il: -0.07221391614049205, bias: -0.1754089633731491}
      stance_knee: {phi_k_st: 0.4747134110707858, dphi_k_st: 0.26021470848348965, bias: -0.06136916459193231}
      swing_knee: {phi_b: 0.16116851868788803, phi_il: 0.020176606000184068, phi_k_st: -0.14180716438155835, phi_k_sw: 0.2700814462654383, phi_a_st: 0.15291591803786464, dphi_t_st: 0.08067549744830795, dphi_il: 0.02142629314438489, dphi_k_sw: -0.20171754573106124, bias: 0.21739856808122573}
      stance_ankle: {phi_il: 0.05403920400327601, phi_k_st: 0.06867485323096457, phi_k_sw: -0.015827537936532708, phi_a_st: -0.570863254235054, phi_a_sw: 0.3879219427791419, dphi_t_st: 0.012124745756573881, dphi_a_st: -0.6078196208510976, dphi_a_sw: -0.31094402356152684, DS: 0.03773349774178071, bias: 0.6503316266664259}
      swing_ankle: {phi_k_sw: -0.01349695012694018, phi_a_sw: -0.4983299264811692, dphi_t_st: -0.07316164436671775, dphi_a_sw: -0.5117046687788296, DS: 0.34433464814624326, bias: 0.667993121421409}

- generation: 4555
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13287152153115706
    learning_rates: {upper_body: 0.9020701736239767, inter_leg: 0.5246875814536209, stance_knee: 1.1584373061207522, swing_knee: 0.46499920641898496, stance_ankle: 0.9784845859732155, swing_ankle: 1.2360570264243926}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4289302857369195, phi_t_st: 0.436978916841262, phi_il: -0.4388862007993586, phi_k_st: -0.23617006243138786, phi_k_sw: -0.3908255145666466, phi_a_st: 0.15385905657878604, phi_a_sw: 0.6912717378936121, dphi_b: 2.2422153049391342, bias: 0.33066404143438183}
      inter_leg: {phi_t_st: -0.7661641939698742, phi_il: -1.6888171392936921, phi_k_st: -0.4114608521186463, phi_a_st: 0.6011869375151657, phi_a_sw: 0.2565951195278005, dphi_b: 0.49679375444476764, dphi_il: -0.9932327373056963, bias: 0.9712579142282652}
      stance_knee: {phi_k_st: -3.0877847591009755, dphi_k_st: -2.270255593787614, bias: 3.1175676631390736}
      swing_knee: {phi_b: -0.27051509400069296, phi_il: 0.196638759837978, phi_k_st: 0.16537066833777198, phi_k_sw: -0.2370051931286842, phi_a_st: -0.29126614645408627, dphi_t_st: -0.21907187430123548, dphi_il: -0.3167399706673777, dphi_k_sw: -0.5348449852154495, bias: -0.09605329966711207}
      stance_ankle: {phi_il: 0.37396519357163777, phi_k_st: 0.4319724826039478, phi_k_sw: -1.023000296991833, phi_a_st: -2.6874008253189072, phi_a_sw: 0.6216769697037148, dphi_t_st: 0.6875009649087562, dphi_a_st: -0.7937575816688365, dphi_a_sw: 1.5969606188453702, DS: -0.5531955516550464, bias: 0.20802446511631587}
      swing_ankle: {phi_k_sw: -0.21555040872317344, phi_a_sw: -0.2211284383611051, dphi_t_st: 0.2745016254943741, dphi_a_sw: -0.49334004713621576, DS: -0.30083393298464006, bias: 0.06385170093154338}
    init:
      upper_body: {phi_b: -0.3583480271642156, phi_t_st: 0.1278681996131207, phi_il: -0.21642599884554012, phi_k_st: 0.020841522441445604, phi_k_sw: -0.03893681097665523, phi_a_st: -0.12902537477974257, phi_a_sw: -0.2470331145813013, dphi_b: -0.926546607911488, bias: 0.16716742452851402}
      inter_leg: {phi_t_st: 0.1230867892915458, phi_il: 0.431471472441333, phi_k_st: 0.10553116879936998, phi_a_st: -0.012524679533069205, phi_a_sw: 0.2329692824512075, dphi_b: 0.06203969087435586, dphi_il: -0.051972279884069626, bias: -0.17478093697563804}
      stance_knee: {phi_k_st: 0.3954143763031831, dphi_k_st: 0.274463391372755, bias: -0.07073739745437684}
      swing_knee: {phi_b: 0.15870646725939822, phi_il: 0.029380989215125514, phi_k_st: -0.14406091723017891, phi_k_sw: 0.26489966019452754, phi_a_st: 0.14514938808744557, dphi_t_st: 0.07352172765899759, dphi_il: 0.020291339157383737, dphi_k_sw: -0.21036919077556324, bias: 0.22588528419724302}
      stance_ankle: {phi_il: 0.046100878687578756, phi_k_st: 0.04761288066782014, phi_k_sw: 0.054942035558493266, phi_a_st: -0.610521730010259, phi_a_sw: 0.39497263954986134, dphi_t_st: 0.0469171911567985, dphi_a_st: -0.5796720105072001, dphi_a_sw: -0.32946586775276004, DS: 0.023499964053357355, bias: 0.6833805964444277}
      swing_ankle: {phi_k_sw: 0.032202305716298195, phi_a_sw: -0.5043881488683458, dphi_t_st: -0.07093457113582351, dphi_a_sw: -0.5229543988729088, DS: 0.35273977124621325, bias: 0.5699956685333485}

- generation: 4556
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2745049419666753
    learning_rates: {upper_body: 0.9185986571062698, inter_leg: 0.5531874103858818, stance_knee: 1.1057487738439524, swing_knee: 0.47040513275336887, stance_ankle: 0.9961326150719245, swing_ankle: 1.2708608411091042}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4247273109241658, phi_t_st: 0.45408313917343057, phi_il: -0.41829475424817975, phi_k_st: -0.24065263536871392, phi_k_sw: -0.42633546678569056, phi_a_st: 0.13258683493031365, phi_a_sw: 0.6855878720777872, dphi_b: 2.217279873087337, bias: 0.33575509117997526}
      inter_leg: {phi_t_st: -0.7668866970939623, phi_il: -1.667887277643492, phi_k_st: -0.420237440425486, phi_a_st: 0.5918556759286272, phi_a_sw: 0.2720924445144577, dphi_b: 0.48519969697245524, dphi_il: -0.9817086022218366, bias: 0.9340649206608638}
      stance_knee: {phi_k_st: -3.0836281812618225, dphi_k_st: -2.264252720628305, bias: 3.0943807393678076}
      swing_knee: {phi_b: -0.2976564071753404, phi_il: 0.194846182133585, phi_k_st: 0.16024278556542276, phi_k_sw: -0.23746063163519654, phi_a_st: -0.281840382545581, dphi_t_st: -0.2270592812091699, dphi_il: -0.32879546236700546, dphi_k_sw: -0.5359385706369298, bias: -0.09615084933227361}
      stance_ankle: {phi_il: 0.3226288144827535, phi_k_st: 0.4377912738015238, phi_k_sw: -1.0365130747364995, phi_a_st: -2.6740510667191644, phi_a_sw: 0.6260833136845068, dphi_t_st: 0.7076015094783831, dphi_a_st: -0.7746861950179852, dphi_a_sw: 1.5935073004767908, DS: -0.557648980745011, bias: 0.21939934090070082}
      swing_ankle: {phi_k_sw: -0.19356323704470746, phi_a_sw: -0.22893049880347557, dphi_t_st: 0.2705929172646946, dphi_a_sw: -0.5036563344547663, DS: -0.31429839623023026, bias: 0.06161969496243461}
    init:
      upper_body: {phi_b: -0.3947054145796005, phi_t_st: 0.17006197504083154, phi_il: -0.21617246150955613, phi_k_st: 0.04121986556234315, phi_k_sw: -0.008014844836097351, phi_a_st: -0.1289350283873962, phi_a_sw: -0.21579841261188315, dphi_b: -0.9053486830954607, bias: 0.15631773748844824}
      inter_leg: {phi_t_st: 0.1280811623735572, phi_il: 0.4682606452237277, phi_k_st: 0.09521296330438034, phi_a_st: -0.02794048177384473, phi_a_sw: 0.23377758476414723, dphi_b: 0.0626852824843749, dphi_il: -0.03865574097493224, bias: -0.17703458416376586}
      stance_knee: {phi_k_st: 0.42162234804907306, dphi_k_st: 0.2427680679927455, bias: -0.07999676782476617}
      swing_knee: {phi_b: 0.1784232116319697, phi_il: 0.03133768610394214, phi_k_st: -0.12996470791750608, phi_k_sw: 0.26669800456060827, phi_a_st: 0.1489807127568472, dphi_t_st: 0.05851680540509866, dphi_il: -0.0084863275985818, dphi_k_sw: -0.20177211252439986, bias: 0.23610845454442367}
      stance_ankle: {phi_il: 0.09053696658524299, phi_k_st: 0.03217234221090273, phi_k_sw: 0.056378378576804694, phi_a_st: -0.6175840689974652, phi_a_sw: 0.39189995023987756, dphi_t_st: 0.01324273204211736, dphi_a_st: -0.6100704288652239, dphi_a_sw: -0.31118643412180214, DS: 0.01865712261400741, bias: 0.6880128629504554}
      swing_ankle: {phi_k_sw: -0.06523238574460338, phi_a_sw: -0.5063389052065838, dphi_t_st: -0.10876446822727551, dphi_a_sw: -0.5277255938733176, DS: 0.34396378988665793, bias: 0.5825357843729496}

- generation: 4557
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.18195175246993672
    learning_rates: {upper_body: 0.914854825852607, inter_leg: 0.5305297203854656, stance_knee: 1.135620051358395, swing_knee: 0.48378596636139115, stance_ankle: 0.9896838557368471, swing_ankle: 1.2932697454363444}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.442790500049001, phi_t_st: 0.4449949885174696, phi_il: -0.4352361208541304, phi_k_st: -0.23538552232684828, phi_k_sw: -0.4333071178541586, phi_a_st: 0.1599748866180584, phi_a_sw: 0.6839579317711498, dphi_b: 2.234611801336378, bias: 0.3547888255746357}
      inter_leg: {phi_t_st: -0.7651367258169651, phi_il: -1.6901618041759419, phi_k_st: -0.41103347242970495, phi_a_st: 0.5908024716090372, phi_a_sw: 0.2685015383967182, dphi_b: 0.47667102979215265, dphi_il: -0.9832765835820939, bias: 0.9477440916258062}
      stance_knee: {phi_k_st: -3.075440167045521, dphi_k_st: -2.270951687525972, bias: 3.104992029823231}
      swing_knee: {phi_b: -0.27015241304786275, phi_il: 0.19893330581263438, phi_k_st: 0.16775462609469954, phi_k_sw: -0.2499381997355861, phi_a_st: -0.27558878772907214, dphi_t_st: -0.22296406551817324, dphi_il: -0.315027262529076, dphi_k_sw: -0.549000780143239, bias: -0.10189944647933502}
      stance_ankle: {phi_il: 0.3218232934442291, phi_k_st: 0.4644834812659939, phi_k_sw: -1.0589489561534409, phi_a_st: -2.6650565691349732, phi_a_sw: 0.6111379000280776, dphi_t_st: 0.7168529507515973, dphi_a_st: -0.7657347544581554, dphi_a_sw: 1.5890942745142196, DS: -0.5230749451256499, bias: 0.1930828002942542}
      swing_ankle: {phi_k_sw: -0.21310018607342673, phi_a_sw: -0.23365905662382638, dphi_t_st: 0.2832444680755793, dphi_a_sw: -0.47279641335316047, DS: -0.2820201374488165, bias: 0.07110056764645736}
    init:
      upper_body: {phi_b: -0.3712843065121232, phi_t_st: 0.18643197964452346, phi_il: -0.2134587338073855, phi_k_st: 0.0430300573910123, phi_k_sw: -0.04613059821910963, phi_a_st: -0.12288041779394833, phi_a_sw: -0.2383363120789045, dphi_b: -0.9110606492873428, bias: 0.1622871933827909}
      inter_leg: {phi_t_st: 0.11954236040167641, phi_il: 0.43437972741275244, phi_k_st: 0.09574726198983313, phi_a_st: -0.01656074200423188, phi_a_sw: 0.23132715226974668, dphi_b: 0.07869186679494711, dphi_il: -0.06905699037838096, bias: -0.17219267383249062}
      stance_knee: {phi_k_st: 0.45871028605239195, dphi_k_st: 0.26009033630979217, bias: -0.07535866047373783}
      swing_knee: {phi_b: 0.1602801326249473, phi_il: 0.023793235741739936, phi_k_st: -0.12689571255381976, phi_k_sw: 0.25158726834571565, phi_a_st: 0.14317193048707674, dphi_t_st: 0.06626705743096176, dphi_il: -0.006758887463737512, dphi_k_sw: -0.1986303792197687, bias: 0.21672054214325884}
      stance_ankle: {phi_il: 0.0866652016209718, phi_k_st: -0.011244272490715244, phi_k_sw: 0.06152272898357937, phi_a_st: -0.6428925797911995, phi_a_sw: 0.384925391529128, dphi_t_st: 0.018736246585776356, dphi_a_st: -0.6028285648376814, dphi_a_sw: -0.30569128401005796, DS: 0.031319151086717074, bias: 0.6674488622459235}
      swing_ankle: {phi_k_sw: -0.02758536835931491, phi_a_sw: -0.5030476218670543, dphi_t_st: -0.07843320727870443, dphi_a_sw: -0.49624088020204654, DS: 0.34900842259996634, bias: 0.5916802276350972}

- generation: 4558
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1877458403374746
    learning_rates: {upper_body: 0.9185565693748616, inter_leg: 0.5211271522342608, stance_knee: 1.1077323900470126, swing_knee: 0.46732336664731583, stance_ankle: 0.9488965484719318, swing_ankle: 1.2803897938383284}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4306748100410795, phi_t_st: 0.4423412241171595, phi_il: -0.43417023616912676, phi_k_st: -0.24650828645521347, phi_k_sw: -0.4271166725452529, phi_a_st: 0.12919339675429495, phi_a_sw: 0.7081683166486149, dphi_b: 2.2125713875020465, bias: 0.35758466331055705}
      inter_leg: {phi_t_st: -0.7591084725481725, phi_il: -1.6697763473033602, phi_k_st: -0.4105180258955555, phi_a_st: 0.6037809774613537, phi_a_sw: 0.25709453855921505, dphi_b: 0.5008344594211909, dphi_il: -0.9936241405985696, bias: 0.9319140640377056}
      stance_knee: {phi_k_st: -3.0672326735412403, dphi_k_st: -2.2388233260553223, bias: 3.1106514767510673}
      swing_knee: {phi_b: -0.2711024567088809, phi_il: 0.1914145896619868, phi_k_st: 0.16895135369077738, phi_k_sw: -0.23824395335314427, phi_a_st: -0.27677601294204035, dphi_t_st: -0.2258534480098665, dphi_il: -0.31730525731962517, dphi_k_sw: -0.542520110207551, bias: -0.09525154812512142}
      stance_ankle: {phi_il: 0.3690367232782613, phi_k_st: 0.42601111409745196, phi_k_sw: -1.0240895949250504, phi_a_st: -2.692671015488259, phi_a_sw: 0.6065612855218511, dphi_t_st: 0.7052399182240672, dphi_a_st: -0.7993637247680044, dphi_a_sw: 1.5979519921752765, DS: -0.5467963956580433, bias: 0.20925603407934223}
      swing_ankle: {phi_k_sw: -0.19957899778581606, phi_a_sw: -0.24505163747020453, dphi_t_st: 0.2699691828244726, dphi_a_sw: -0.48948877301413374, DS: -0.2680087439885899, bias: 0.07041017004358785}
    init:
      upper_body: {phi_b: -0.36065987035716573, phi_t_st: 0.12161112599946476, phi_il: -0.20865691168692216, phi_k_st: 0.018317158836454205, phi_k_sw: -0.021145721777695914, phi_a_st: -0.08749362132643036, phi_a_sw: -0.22614644446382473, dphi_b: -0.9025441990942311, bias: 0.17750960104041133}
      inter_leg: {phi_t_st: 0.11751891979771217, phi_il: 0.4655557147321068, phi_k_st: 0.09654931280721434, phi_a_st: -0.02832320365121077, phi_a_sw: 0.23458117135527665, dphi_b: 0.06160269491150611, dphi_il: -0.04995243214438788, bias: -0.16833990884572897}
      stance_knee: {phi_k_st: 0.41555407469208017, dphi_k_st: 0.2762092262362539, bias: -0.05827176107569972}
      swing_knee: {phi_b: 0.16309596838090745, phi_il: 0.02834289415581712, phi_k_st: -0.14255696058029704, phi_k_sw: 0.2655321359902457, phi_a_st: 0.14642435894589337, dphi_t_st: 0.05804424399034496, dphi_il: 0.022110494473137895, dphi_k_sw: -0.20635212144270387, bias: 0.21647059651318973}
      stance_ankle: {phi_il: 0.06268100723280538, phi_k_st: 0.03295950601279587, phi_k_sw: 0.07244049109067593, phi_a_st: -0.5630356985268903, phi_a_sw: 0.3924959939510817, dphi_t_st: 0.008401944061604364, dphi_a_st: -0.5782105533062498, dphi_a_sw: -0.32591680315419924, DS: 0.015207962455759907, bias: 0.6660959350104575}
      swing_ankle: {phi_k_sw: 0.028440190154987416, phi_a_sw: -0.49205310389070417, dphi_t_st: -0.08514951374799273, dphi_a_sw: -0.5234160213398957, DS: 0.31313938085862725, bias: 0.5665027200608604}

- generation: 4559
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.20771349986600277
    learning_rates: {upper_body: 0.9029416182700226, inter_leg: 0.5328743573805057, stance_knee: 1.1323803847090896, swing_knee: 0.4863150412568434, stance_ankle: 0.984937044244863, swing_ankle: 1.292076323004265}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4401924630396366, phi_t_st: 0.44063697712668537, phi_il: -0.43045505270606715, phi_k_st: -0.2370051613179222, phi_k_sw: -0.4315778632290304, phi_a_st: 0.1633899879198491, phi_a_sw: 0.6830941449159024, dphi_b: 2.238769464724158, bias: 0.34823270055404537}
      inter_leg: {phi_t_st: -0.7683319408707229, phi_il: -1.6940159706152969, phi_k_st: -0.4147414644118943, phi_a_st: 0.5918805755793207, phi_a_sw: 0.2649172859950923, dphi_b: 0.4766292899223435, dphi_il: -0.98948229848408, bias: 0.9457565775365592}
      stance_knee: {phi_k_st: -3.0670852992710884, dphi_k_st: -2.2794872140835336, bias: 3.097786202723663}
      swing_knee: {phi_b: -0.26741290977152316, phi_il: 0.1987199092787099, phi_k_st: 0.17015480414001907, phi_k_sw: -0.24904730464742453, phi_a_st: -0.2781881086695884, dphi_t_st: -0.22171013621668156, dphi_il: -0.31718186441532537, dphi_k_sw: -0.5494804938798274, bias: -0.10112878912042202}
      stance_ankle: {phi_il: 0.31659201299584677, phi_k_st: 0.4624601916022865, phi_k_sw: -1.059227185458313, phi_a_st: -2.6610544835114576, phi_a_sw: 0.6121331932229344, dphi_t_st: 0.7153932185555109, dphi_a_st: -0.7663475236941675, dphi_a_sw: 1.5858580100403448, DS: -0.5161760506093266, bias: 0.20096597996745316}
      swing_ankle: {phi_k_sw: -0.21203703128242068, phi_a_sw: -0.23649170129017766, dphi_t_st: 0.285258525081424, dphi_a_sw: -0.4801459148653194, DS: -0.2784593650371501, bias: 0.07730307488981825}
    init:
      upper_body: {phi_b: -0.37136434884178265, phi_t_st: 0.19401975285932407, phi_il: -0.21621230390796187, phi_k_st: 0.046270583612641594, phi_k_sw: -0.0423984118995087, phi_a_st: -0.12424277956771228, phi_a_sw: -0.23302807167629758, dphi_b: -0.9119190915262941, bias: 0.16408488095020718}
      inter_leg: {phi_t_st: 0.12414267048244951, phi_il: 0.4355747822637436, phi_k_st: 0.0952235589072336, phi_a_st: -0.015623720584274378, phi_a_sw: 0.22744714005534417, dphi_b: 0.07835824135297106, dphi_il: -0.06938212703001768, bias: -0.17596825077299572}
      stance_knee: {phi_k_st: 0.45448546865496625, dphi_k_st: 0.25112765104761736, bias: -0.067247114196644}
      swing_knee: {phi_b: 0.1634237031932095, phi_il: 0.022908554043703164, phi_k_st: -0.12443853424420415, phi_k_sw: 0.25325791729518354, phi_a_st: 0.14453637294714597, dphi_t_st: 0.06190271285069955, dphi_il: -0.009874063233162707, dphi_k_sw: -0.19902806060985168, bias: 0.21939876327860827}
      stance_ankle: {phi_il: 0.09324874272751577, phi_k_st: -0.016473580094683245, phi_k_sw: 0.05249222153431859, phi_a_st: -0.6504604449169425, phi_a_sw: 0.37875573819492625, dphi_t_st: 0.016584203297260708, dphi_a_st: -0.5971565008997732, dphi_a_sw: -0.30686672048647823, DS: 0.034266706013156234, bias: 0.6779854032127405}
      swing_ankle: {phi_k_sw: -0.027369971253403794, phi_a_sw: -0.5041290008595851, dphi_t_st: -0.08551603561845122, dphi_a_sw: -0.49917647373982404, DS: 0.34692806874836496, bias: 0.578401692215708}

- generation: 4560
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.0976859715812341
    learning_rates: {upper_body: 0.9163749230553766, inter_leg: 0.5499990439540314, stance_knee: 1.121690054525248, swing_knee: 0.48378596636139115, stance_ankle: 0.9687950231642353, swing_ankle: 1.2909147907383094}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4516362512925969, phi_t_st: 0.4323696955760867, phi_il: -0.4065437106244404, phi_k_st: -0.23538552232684828, phi_k_sw: -0.4333071178541586, phi_a_st: 0.13870465930754708, phi_a_sw: 0.6861175738970463, dphi_b: 2.246235027023073, bias: 0.3566379484318678}
      inter_leg: {phi_t_st: -0.7651367258169651, phi_il: -1.6987058964116808, phi_k_st: -0.41103347242970495, phi_a_st: 0.5916412260298494, phi_a_sw: 0.2772879660652573, dphi_b: 0.478699948664144, dphi_il: -0.9915382467245365, bias: 0.9477440916258062}
      stance_knee: {phi_k_st: -3.075440167045521, dphi_k_st: -2.287427908510624, bias: 3.12504391024961}
      swing_knee: {phi_b: -0.2543533374485171, phi_il: 0.19893330581263438, phi_k_st: 0.15916551545403074, phi_k_sw: -0.2480918075517477, phi_a_st: -0.27351996950142476, dphi_t_st: -0.22296406551817324, dphi_il: -0.3203884665298684, dphi_k_sw: -0.545856924384345, bias: -0.09854604427630285}
      stance_ankle: {phi_il: 0.3218232934442291, phi_k_st: 0.4272088216530095, phi_k_sw: -1.0214873774998119, phi_a_st: -2.6818378685766997, phi_a_sw: 0.6111379000280776, dphi_t_st: 0.714578360780083, dphi_a_st: -0.7722736149415741, dphi_a_sw: 1.5890942745142196, DS: -0.5372019495339116, bias: 0.1930828002942542}
      swing_ankle: {phi_k_sw: -0.20171531835699208, phi_a_sw: -0.21653527929934963, dphi_t_st: 0.3171879233118642, dphi_a_sw: -0.47279641335316047, DS: -0.2834013268884331, bias: 0.09652146785584229}
    init:
      upper_body: {phi_b: -0.3855934390818939, phi_t_st: 0.1570658851275894, phi_il: -0.21792554136759773, phi_k_st: 0.0430300573910123, phi_k_sw: -0.04613059821910963, phi_a_st: -0.12726824388054742, phi_a_sw: -0.22962090440577984, dphi_b: -0.966389556818365, bias: 0.1621070504550115}
      inter_leg: {phi_t_st: 0.11954236040167641, phi_il: 0.4661361866523145, phi_k_st: 0.09574726198983313, phi_a_st: -0.046503518271087445, phi_a_sw: 0.23130244565523353, dphi_b: 0.0730675086643536, dphi_il: -0.036501144406004424, bias: -0.17219267383249062}
      stance_knee: {phi_k_st: 0.45871028605239195, dphi_k_st: 0.2725606890594033, bias: -0.04956031900318403}
      swing_knee: {phi_b: 0.2422378821892771, phi_il: 0.023793235741739936, phi_k_st: -0.15280538491863271, phi_k_sw: 0.2713723207107766, phi_a_st: 0.14952895540626396, dphi_t_st: 0.06626705743096176, dphi_il: 0.011118301109495144, dphi_k_sw: -0.209637404219741, bias: 0.21749437570397384}
      stance_ankle: {phi_il: 0.0866652016209718, phi_k_st: 0.05534381153601917, phi_k_sw: 0.06986170152168894, phi_a_st: -0.5599286811238879, phi_a_sw: 0.384925391529128, dphi_t_st: 0.02319760030023524, dphi_a_st: -0.6165049830298982, dphi_a_sw: -0.30569128401005796, DS: 0.01587618627361096, bias: 0.6674488622459235}
      swing_ankle: {phi_k_sw: -0.017832252109782967, phi_a_sw: -0.4939742227181105, dphi_t_st: -0.08366011133397899, dphi_a_sw: -0.49624088020204654, DS: 0.3454369350785669, bias: 0.6194987849518416}

- generation: 4561
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13285527287612686
    learning_rates: {upper_body: 0.9198034027919698, inter_leg: 0.5198130624520925, stance_knee: 1.1134389584161606, swing_knee: 0.4780804906183221, stance_ankle: 0.9695465612219962, swing_ankle: 1.2843503515243455}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4618763001585648, phi_t_st: 0.461026056107986, phi_il: -0.37259089606986184, phi_k_st: -0.240817715744946, phi_k_sw: -0.4372315444088499, phi_a_st: 0.16102179695571903, phi_a_sw: 0.7016128426633762, dphi_b: 2.2344458643184972, bias: 0.35442638653106023}
      inter_leg: {phi_t_st: -0.7728826156134802, phi_il: -1.6679680271200057, phi_k_st: -0.42644448940287477, phi_a_st: 0.6052803366479123, phi_a_sw: 0.2510090378642841, dphi_b: 0.4927592183695114, dphi_il: -0.9926453745679777, bias: 0.9422582285454426}
      stance_knee: {phi_k_st: -3.0728363556191187, dphi_k_st: -2.2974589829895904, bias: 3.118870111558267}
      swing_knee: {phi_b: -0.29387714651589325, phi_il: 0.19746349153160528, phi_k_st: 0.16657208062058307, phi_k_sw: -0.24546973293409313, phi_a_st: -0.2850956430191845, dphi_t_st: -0.22080457314342739, dphi_il: -0.31022210363844277, dphi_k_sw: -0.5318843859700089, bias: -0.10102931262842504}
      stance_ankle: {phi_il: 0.3772296439775868, phi_k_st: 0.4155735099478401, phi_k_sw: -1.0228467117960385, phi_a_st: -2.7090438498706066, phi_a_sw: 0.6165389384450846, dphi_t_st: 0.6992324639364953, dphi_a_st: -0.7634374508329305, dphi_a_sw: 1.5712120539681373, DS: -0.5478330893493836, bias: 0.21309809481479794}
      swing_ankle: {phi_k_sw: -0.20295128950737612, phi_a_sw: -0.24726618227422975, dphi_t_st: 0.30123594860813707, dphi_a_sw: -0.49147565919542785, DS: -0.29293627206414985, bias: 0.08056254022720388}
    init:
      upper_body: {phi_b: -0.36743985175150257, phi_t_st: 0.1270112669135363, phi_il: -0.22434152021105205, phi_k_st: 0.04457745928120077, phi_k_sw: -0.01746757903170602, phi_a_st: -0.1250864041702323, phi_a_sw: -0.2373463631701853, dphi_b: -0.9221982603929078, bias: 0.16440908740624172}
      inter_leg: {phi_t_st: 0.11956698471834394, phi_il: 0.48483133974693454, phi_k_st: 0.10979472220466532, phi_a_st: -0.032369991793237476, phi_a_sw: 0.2303723670572744, dphi_b: 0.08030252539451113, dphi_il: -0.055508335231626973, bias: -0.1875043519535176}
      stance_knee: {phi_k_st: 0.4077779082587779, dphi_k_st: 0.28050697061562896, bias: -0.06654920669181498}
      swing_knee: {phi_b: 0.17190606329317407, phi_il: 0.027486055568287118, phi_k_st: -0.12555281041288363, phi_k_sw: 0.2684014361061292, phi_a_st: 0.14464356927017, dphi_t_st: 0.0746903025311652, dphi_il: 0.01699262931774659, dphi_k_sw: -0.2034010318591265, bias: 0.2152735371079418}
      stance_ankle: {phi_il: 0.051016517431729906, phi_k_st: 0.02419446851744659, phi_k_sw: 0.07168162788084662, phi_a_st: -0.5889844293181368, phi_a_sw: 0.4001325647966069, dphi_t_st: 0.009423964558358533, dphi_a_st: -0.596508418173128, dphi_a_sw: -0.30987476612407877, DS: 0.01517741167544569, bias: 0.6564553066403376}
      swing_ankle: {phi_k_sw: 0.005679515690282081, phi_a_sw: -0.5206307656872061, dphi_t_st: -0.08585421281773034, dphi_a_sw: -0.5335274127702577, DS: 0.36026050993665804, bias: 0.5587968144766808}

- generation: 4562
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1522257150311344
    learning_rates: {upper_body: 0.9305219731340217, inter_leg: 0.565623294984828, stance_knee: 1.1709777436344975, swing_knee: 0.4797391486585072, stance_ankle: 0.9392025000759168, swing_ankle: 1.295335589115205}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4374458496430995, phi_t_st: 0.47876965770557256, phi_il: -0.4200358643161394, phi_k_st: -0.22975722720775224, phi_k_sw: -0.42791096057331174, phi_a_st: 0.16156905161388124, phi_a_sw: 0.7147455831245346, dphi_b: 2.2384262576118554, bias: 0.35375125675188057}
      inter_leg: {phi_t_st: -0.7561132322000008, phi_il: -1.6822950550506237, phi_k_st: -0.41693121678681744, phi_a_st: 0.6016228760422476, phi_a_sw: 0.26106556431771627, dphi_b: 0.48374143231323896, dphi_il: -0.9882219700969477, bias: 0.9426459137866812}
      stance_knee: {phi_k_st: -3.0869313917105927, dphi_k_st: -2.2519493242731636, bias: 3.108461879256235}
      swing_knee: {phi_b: -0.2700257862815259, phi_il: 0.21387325872431653, phi_k_st: 0.16692777999249886, phi_k_sw: -0.23491171249923717, phi_a_st: -0.2762924897168727, dphi_t_st: -0.22648163537990645, dphi_il: -0.3195951687166345, dphi_k_sw: -0.5323784252579974, bias: -0.10027850805045913}
      stance_ankle: {phi_il: 0.3676020903215906, phi_k_st: 0.4290152503673356, phi_k_sw: -1.0378046414294961, phi_a_st: -2.6961331790759875, phi_a_sw: 0.6341535106697544, dphi_t_st: 0.6806226740278202, dphi_a_st: -0.7841469563659567, dphi_a_sw: 1.602325111191019, DS: -0.545229223141727, bias: 0.22633974892974096}
      swing_ankle: {phi_k_sw: -0.22035412344925426, phi_a_sw: -0.25603509086220616, dphi_t_st: 0.31428820917801414, dphi_a_sw: -0.5042475954789022, DS: -0.277885377910826, bias: 0.06941015187359234}
    init:
      upper_body: {phi_b: -0.36314385148445255, phi_t_st: 0.17386659061108006, phi_il: -0.20252660301112405, phi_k_st: 0.03556972420200377, phi_k_sw: 0.0016079099751521633, phi_a_st: -0.1503885165804871, phi_a_sw: -0.2289297112299175, dphi_b: -0.9374653136398486, bias: 0.17516431677472538}
      inter_leg: {phi_t_st: 0.11360086099842391, phi_il: 0.4790935006911077, phi_k_st: 0.08872701467261357, phi_a_st: -0.01005492370452977, phi_a_sw: 0.23242952243777146, dphi_b: 0.07508924792736467, dphi_il: -0.04887569063920016, bias: -0.18037424687107134}
      stance_knee: {phi_k_st: 0.3807765267783265, dphi_k_st: 0.24985071023235114, bias: -0.058334394807832264}
      swing_knee: {phi_b: 0.1644426407533579, phi_il: 0.009013742160952421, phi_k_st: -0.12332839536170513, phi_k_sw: 0.27126785555747035, phi_a_st: 0.14391488081394102, dphi_t_st: 0.06375132869994155, dphi_il: 0.018966494210786188, dphi_k_sw: -0.20521417229021988, bias: 0.22131413560869215}
      stance_ankle: {phi_il: 0.06831062362913286, phi_k_st: 0.03773549976574191, phi_k_sw: -0.017435442633122748, phi_a_st: -0.5781654351862905, phi_a_sw: 0.347992617897424, dphi_t_st: 0.047745142750557384, dphi_a_st: -0.6468819864902183, dphi_a_sw: -0.30668538476796026, DS: 0.002247727624179831, bias: 0.6822194916260825}
      swing_ankle: {phi_k_sw: 0.05115642690420767, phi_a_sw: -0.5136350434976598, dphi_t_st: -0.09121335277846415, dphi_a_sw: -0.5290266815948205, DS: 0.3105808526932472, bias: 0.5863845529894223}

- generation: 4563
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09471083348709361
    learning_rates: {upper_body: 0.9196048260361993, inter_leg: 0.574044727363806, stance_knee: 1.0886721901073804, swing_knee: 0.4863578001983242, stance_ankle: 1.0096829783892027, swing_ankle: 1.2904600177008287}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.432112207088009, phi_t_st: 0.4747030827340652, phi_il: -0.40687457887055695, phi_k_st: -0.25264242499571027, phi_k_sw: -0.43779434871155565, phi_a_st: 0.15094244578531682, phi_a_sw: 0.6986897252743248, dphi_b: 2.2244172578439496, bias: 0.3689266421969835}
      inter_leg: {phi_t_st: -0.7728634644541355, phi_il: -1.681363604172977, phi_k_st: -0.40848788051698154, phi_a_st: 0.5933985488306883, phi_a_sw: 0.2747140843055556, dphi_b: 0.5035407422146327, dphi_il: -0.9816553922878879, bias: 0.9405495965911335}
      stance_knee: {phi_k_st: -3.051509740849868, dphi_k_st: -2.2771726626299618, bias: 3.107065168658294}
      swing_knee: {phi_b: -0.2644537975743714, phi_il: 0.19457876234565133, phi_k_st: 0.1631511226095425, phi_k_sw: -0.24439484937336806, phi_a_st: -0.2885694491105475, dphi_t_st: -0.2313033744068537, dphi_il: -0.3337277474525709, dphi_k_sw: -0.553127599132167, bias: -0.0953931609532349}
      stance_ankle: {phi_il: 0.3532664056469521, phi_k_st: 0.41567468114424194, phi_k_sw: -1.030748010481825, phi_a_st: -2.6900781000867635, phi_a_sw: 0.6260900935840443, dphi_t_st: 0.7090683890487766, dphi_a_st: -0.7728978305003258, dphi_a_sw: 1.6106630445631778, DS: -0.5260611615794993, bias: 0.22408345419862818}
      swing_ankle: {phi_k_sw: -0.21128317428675222, phi_a_sw: -0.21575427882181542, dphi_t_st: 0.2960590628841335, dphi_a_sw: -0.4923244609990024, DS: -0.28561181990418183, bias: 0.07678241815381705}
    init:
      upper_body: {phi_b: -0.35495405863786017, phi_t_st: 0.20334861243658656, phi_il: -0.1955439856800701, phi_k_st: 0.018948367818272333, phi_k_sw: -0.03850892533704846, phi_a_st: -0.13314667175050854, phi_a_sw: -0.2594232359273331, dphi_b: -0.9423246085754861, bias: 0.16009348082814379}
      inter_leg: {phi_t_st: 0.1385876491104284, phi_il: 0.44521315217105095, phi_k_st: 0.0902008926816592, phi_a_st: -0.014703902469312217, phi_a_sw: 0.23268113101569024, dphi_b: 0.0518625403620995, dphi_il: -0.061783261342369666, bias: -0.17329347049394955}
      stance_knee: {phi_k_st: 0.3661433444086059, dphi_k_st: 0.2788915789482718, bias: -0.07455454411649495}
      swing_knee: {phi_b: 0.24241189095162125, phi_il: 0.02309911257170542, phi_k_st: -0.13863421760623046, phi_k_sw: 0.262251588002624, phi_a_st: 0.1449914536730098, dphi_t_st: 0.0790795250841876, dphi_il: -0.012853473754523262, dphi_k_sw: -0.19576586521792314, bias: 0.22411720024552897}
      stance_ankle: {phi_il: 0.05282044401750799, phi_k_st: 0.02690022784635094, phi_k_sw: 0.08040708081637322, phi_a_st: -0.578529368672245, phi_a_sw: 0.39719735239195925, dphi_t_st: 0.024152405454807173, dphi_a_st: -0.6266797928092829, dphi_a_sw: -0.3169554561890584, DS: 0.02419488791126052, bias: 0.6779625943744059}
      swing_ankle: {phi_k_sw: 0.012283211740614218, phi_a_sw: -0.5228422238444995, dphi_t_st: -0.08850269305455437, dphi_a_sw: -0.5036471102773732, DS: 0.34216618114607683, bias: 0.6324598661016227}

- generation: 4564
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.15477042303207955
    learning_rates: {upper_body: 0.9320624391090078, inter_leg: 0.5352699515638764, stance_knee: 1.1489511094547937, swing_knee: 0.47565521628330987, stance_ankle: 0.9741781126281214, swing_ankle: 1.2496261147023446}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4588698373003082, phi_t_st: 0.43756495859555733, phi_il: -0.4154160545023251, phi_k_st: -0.2584002138524804, phi_k_sw: -0.43481343986468984, phi_a_st: 0.14434956940918553, phi_a_sw: 0.7019120086048071, dphi_b: 2.173823932994359, bias: 0.3457110700008776}
      inter_leg: {phi_t_st: -0.7683319408707229, phi_il: -1.692743238411111, phi_k_st: -0.4180966357228927, phi_a_st: 0.5906951210603881, phi_a_sw: 0.2534280651408634, dphi_b: 0.49323964998468806, dphi_il: -0.9780303461921704, bias: 0.9399391455034002}
      stance_knee: {phi_k_st: -3.078751271000428, dphi_k_st: -2.2365869717838955, bias: 3.104992029823231}
      swing_knee: {phi_b: -0.26599754203237425, phi_il: 0.1992554861523981, phi_k_st: 0.1571835452125819, phi_k_sw: -0.2426295582083592, phi_a_st: -0.26734844997154356, dphi_t_st: -0.237691099135824, dphi_il: -0.33128874778741924, dphi_k_sw: -0.5382937315682655, bias: -0.09751882597113962}
      stance_ankle: {phi_il: 0.3375107166951795, phi_k_st: 0.42846984407436944, phi_k_sw: -1.0335866071446058, phi_a_st: -2.710368272677781, phi_a_sw: 0.6284667246994939, dphi_t_st: 0.6989286210958183, dphi_a_st: -0.7686304420868625, dphi_a_sw: 1.5716241695079571, DS: -0.5184162157973456, bias: 0.20865864096012832}
      swing_ankle: {phi_k_sw: -0.1950589177330253, phi_a_sw: -0.24186394628607671, dphi_t_st: 0.2935293397821872, dphi_a_sw: -0.47214854717409643, DS: -0.2963790463726492, bias: 0.07730307488981825}
    init:
      upper_body: {phi_b: -0.34137022526017, phi_t_st: 0.1707229438177128, phi_il: -0.21967756211856915, phi_k_st: 0.023898237914239465, phi_k_sw: -0.01698832871277452, phi_a_st: -0.11917426768866979, phi_a_sw: -0.2249973860945696, dphi_b: -0.9334335480001225, bias: 0.17558947111332968}
      inter_leg: {phi_t_st: 0.12414267048244951, phi_il: 0.4462112342442327, phi_k_st: 0.09571149026491815, phi_a_st: -0.0178335122238081, phi_a_sw: 0.23164310495915352, dphi_b: 0.08350482422618852, dphi_il: -0.0711699852151575, bias: -0.1719459844077426}
      stance_knee: {phi_k_st: 0.4052718231205285, dphi_k_st: 0.23500933562691936, bias: -0.07535866047373783}
      swing_knee: {phi_b: 0.16254198064324235, phi_il: 0.03381776263555102, phi_k_st: -0.14418081927244977, phi_k_sw: 0.2693761887139329, phi_a_st: 0.13113472359644476, dphi_t_st: 0.07990667259397383, dphi_il: -0.004698366249925555, dphi_k_sw: -0.20385290372966414, bias: 0.22694950360581773}
      stance_ankle: {phi_il: 0.0592069372355519, phi_k_st: 0.05748623639277676, phi_k_sw: -0.005499551475500807, phi_a_st: -0.5838675388662201, phi_a_sw: 0.39581396668950825, dphi_t_st: 0.04937336098419349, dphi_a_st: -0.6292861119794467, dphi_a_sw: -0.3075689067319092, DS: 0.018564308114198597, bias: 0.6923392269295815}
      swing_ankle: {phi_k_sw: -0.0032022948071157888, phi_a_sw: -0.5137737713869313, dphi_t_st: -0.09222361958410427, dphi_a_sw: -0.4601834126899017, DS: 0.3329055089695572, bias: 0.578401692215708}

- generation: 4565
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2422537189562547
    learning_rates: {upper_body: 0.924412535137306, inter_leg: 0.5405493695481879, stance_knee: 1.118349691945551, swing_knee: 0.4520268989384308, stance_ankle: 0.9926661351627089, swing_ankle: 1.3003420831054953}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4482596355794513, phi_t_st: 0.4570489228280429, phi_il: -0.4130704623127633, phi_k_st: -0.2510015834369104, phi_k_sw: -0.42706615579501805, phi_a_st: 0.1538853268610004, phi_a_sw: 0.699783084375801, dphi_b: 2.225770364129223, bias: 0.3596880549083732}
      inter_leg: {phi_t_st: -0.7556004699352036, phi_il: -1.6646968038254508, phi_k_st: -0.4051811426852157, phi_a_st: 0.6042000470462398, phi_a_sw: 0.26153868770407424, dphi_b: 0.48113778225602816, dphi_il: -0.9757262178890832, bias: 0.93205159746421}
      stance_knee: {phi_k_st: -3.091838424823072, dphi_k_st: -2.2458881349368727, bias: 3.112807388555181}
      swing_knee: {phi_b: -0.2609164179487554, phi_il: 0.19214115086188213, phi_k_st: 0.16706401078167626, phi_k_sw: -0.24150305779301084, phi_a_st: -0.28775376558135435, dphi_t_st: -0.22868428050859924, dphi_il: -0.33392618074792413, dphi_k_sw: -0.5322849530690343, bias: -0.10184185629672332}
      stance_ankle: {phi_il: 0.36670446481106284, phi_k_st: 0.4286954120925552, phi_k_sw: -1.039853218068676, phi_a_st: -2.704127661737563, phi_a_sw: 0.6250881928443667, dphi_t_st: 0.7066518147729254, dphi_a_st: -0.7677515229619336, dphi_a_sw: 1.583759321215802, DS: -0.5178559410160274, bias: 0.2129842405889234}
      swing_ankle: {phi_k_sw: -0.21415847990547707, phi_a_sw: -0.2378704174041753, dphi_t_st: 0.28562899352187465, dphi_a_sw: -0.4796407587398924, DS: -0.30843352371802446, bias: 0.08056487171471897}
    init:
      upper_body: {phi_b: -0.3500627896882478, phi_t_st: 0.12090760721773341, phi_il: -0.22720210088154397, phi_k_st: 0.019187369306861254, phi_k_sw: 0.001963919045672761, phi_a_st: -0.11944323526534412, phi_a_sw: -0.24325344540824534, dphi_b: -0.9374436319648709, bias: 0.16188668283543786}
      inter_leg: {phi_t_st: 0.11410150565157745, phi_il: 0.47597673468012125, phi_k_st: 0.0898852650705981, phi_a_st: -0.0317175926547238, phi_a_sw: 0.22872811940156396, dphi_b: 0.06617776145408846, dphi_il: -0.07256058002675521, bias: -0.16776233297770465}
      stance_knee: {phi_k_st: 0.37386053897547494, dphi_k_st: 0.24571997424883824, bias: -0.07074753087696883}
      swing_knee: {phi_b: 0.16507374240859257, phi_il: 0.03597975456060434, phi_k_st: -0.12599469615806877, phi_k_sw: 0.26655079697520584, phi_a_st: 0.14075969384625006, dphi_t_st: 0.08769016208135896, dphi_il: -0.009266059033099665, dphi_k_sw: -0.2007612873218578, bias: 0.2190299086987956}
      stance_ankle: {phi_il: 0.061693817835415686, phi_k_st: 0.05492369007181856, phi_k_sw: 0.005198012510969361, phi_a_st: -0.5792862024768973, phi_a_sw: 0.37193751823594734, dphi_t_st: 0.028667608083245002, dphi_a_st: -0.5900201065475584, dphi_a_sw: -0.3319022473212771, DS: 0.020269514486828205, bias: 0.6875482888128986}
      swing_ankle: {phi_k_sw: 0.015932146290799837, phi_a_sw: -0.4950412302363562, dphi_t_st: -0.08511521234489543, dphi_a_sw: -0.4938049529829685, DS: 0.382852425289904, bias: 0.6869172950619834}

- generation: 4566
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.10174375152659118
    learning_rates: {upper_body: 0.9084035042328524, inter_leg: 0.518142307378013, stance_knee: 1.114076930206728, swing_knee: 0.4645851260393228, stance_ankle: 0.9763225121122655, swing_ankle: 1.2461306250149113}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4517145247412373, phi_t_st: 0.48349205695344205, phi_il: -0.40910265452373534, phi_k_st: -0.24539099572530618, phi_k_sw: -0.438927842025464, phi_a_st: 0.15445639094038505, phi_a_sw: 0.6913257970164417, dphi_b: 2.217066090286487, bias: 0.35829957119231115}
      inter_leg: {phi_t_st: -0.7674854996037043, phi_il: -1.6801179076832915, phi_k_st: -0.419679200535328, phi_a_st: 0.5938275009718893, phi_a_sw: 0.25499012095610657, dphi_b: 0.49551869083192973, dphi_il: -0.9715725482328793, bias: 0.9383140624077493}
      stance_knee: {phi_k_st: -3.0749144686344754, dphi_k_st: -2.2841873125289354, bias: 3.0759665651624943}
      swing_knee: {phi_b: -0.2643461993076312, phi_il: 0.20124151755323472, phi_k_st: 0.1634452873116371, phi_k_sw: -0.24012051490359193, phi_a_st: -0.265513773682942, dphi_t_st: -0.22886855353035723, dphi_il: -0.32312062533008046, dphi_k_sw: -0.549217913934465, bias: -0.10594536080095805}
      stance_ankle: {phi_il: 0.38412453092440035, phi_k_st: 0.4509385563099469, phi_k_sw: -1.0435689995204842, phi_a_st: -2.7025121307480258, phi_a_sw: 0.6249949014443684, dphi_t_st: 0.6897020663192565, dphi_a_st: -0.8249295068806137, dphi_a_sw: 1.5823015597854944, DS: -0.5356014238690587, bias: 0.19531699118286805}
      swing_ankle: {phi_k_sw: -0.20841597556616204, phi_a_sw: -0.23254540421054914, dphi_t_st: 0.2824615536073125, dphi_a_sw: -0.48555664279748484, DS: -0.2659794042375451, bias: 0.07073810829258997}
    init:
      upper_body: {phi_b: -0.3489044950134084, phi_t_st: 0.19651568700993202, phi_il: -0.22254945226341888, phi_k_st: 0.05588976754025145, phi_k_sw: -0.04341973803233845, phi_a_st: -0.14179811935548164, phi_a_sw: -0.27972793857350425, dphi_b: -0.9211968026121216, bias: 0.14986691953117512}
      inter_leg: {phi_t_st: 0.11960651935826444, phi_il: 0.4758550449767326, phi_k_st: 0.09321869602629256, phi_a_st: -0.0524998255330147, phi_a_sw: 0.22713567481352506, dphi_b: 0.07921287512218848, dphi_il: -0.06398562106371893, bias: -0.17581013532969955}
      stance_knee: {phi_k_st: 0.4065101992524112, dphi_k_st: 0.27916066251660526, bias: -0.0623245187014318}
      swing_knee: {phi_b: 0.24403186566926305, phi_il: 0.030001095809480877, phi_k_st: -0.14030390016588198, phi_k_sw: 0.26438619236723, phi_a_st: 0.14320016015055675, dphi_t_st: 0.07602804800638921, dphi_il: -0.020606739898205974, dphi_k_sw: -0.19682390728823237, bias: 0.21578508245121678}
      stance_ankle: {phi_il: 0.04482227037489924, phi_k_st: 0.044851101854369566, phi_k_sw: -0.019602041747960743, phi_a_st: -0.5813547424244306, phi_a_sw: 0.36328005029179666, dphi_t_st: 0.02680742257682094, dphi_a_st: -0.5778342575610442, dphi_a_sw: -0.3231268244353012, DS: 0.03281936180421127, bias: 0.6899876357336525}
      swing_ankle: {phi_k_sw: 0.028660014253905942, phi_a_sw: -0.5163681402712502, dphi_t_st: -0.09272115082937067, dphi_a_sw: -0.520845462927897, DS: 0.3073864293976123, bias: 0.5505990851630376}

- generation: 4567
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.10026592643717047
    learning_rates: {upper_body: 0.9016580887404978, inter_leg: 0.5145100719071332, stance_knee: 1.1357498759318125, swing_knee: 0.46962875502681795, stance_ankle: 0.9781899021254137, swing_ankle: 1.2456767925368932}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.460414319697896, phi_t_st: 0.4688635084084891, phi_il: -0.40511099723792, phi_k_st: -0.2449876228339236, phi_k_sw: -0.44688566268573987, phi_a_st: 0.1534439949832909, phi_a_sw: 0.6887221676340243, dphi_b: 2.2203460781481645, bias: 0.34721766324255027}
      inter_leg: {phi_t_st: -0.7675218765413055, phi_il: -1.6816367464493847, phi_k_st: -0.421507307443025, phi_a_st: 0.5930191121178977, phi_a_sw: 0.2580160751417956, dphi_b: 0.48176182696387554, dphi_il: -0.9751672344639338, bias: 0.9404556875802347}
      stance_knee: {phi_k_st: -3.0693662113560323, dphi_k_st: -2.271828586428791, bias: 3.0887698787649067}
      swing_knee: {phi_b: -0.26343778771761955, phi_il: 0.2004924708556433, phi_k_st: 0.15821470164825935, phi_k_sw: -0.2430713065233431, phi_a_st: -0.2685766257797314, dphi_t_st: -0.23125570249823146, dphi_il: -0.3260793639836165, dphi_k_sw: -0.5480109954563733, bias: -0.1033794480403194}
      stance_ankle: {phi_il: 0.37320630089516804, phi_k_st: 0.444098312229909, phi_k_sw: -1.008274529700316, phi_a_st: -2.6525246772575883, phi_a_sw: 0.6281114253366162, dphi_t_st: 0.7295922243528996, dphi_a_st: -0.8188568323793983, dphi_a_sw: 1.5758473003325493, DS: -0.5376004828267151, bias: 0.20201051262474123}
      swing_ankle: {phi_k_sw: -0.22151393784148884, phi_a_sw: -0.23807745522138074, dphi_t_st: 0.2873805766407538, dphi_a_sw: -0.48462893003119806, DS: -0.2767606546347904, bias: 0.07112126812819466}
    init:
      upper_body: {phi_b: -0.33519043293636647, phi_t_st: 0.19625979581284406, phi_il: -0.18793910250837523, phi_k_st: 0.06129299705033899, phi_k_sw: -0.02851886608201145, phi_a_st: -0.11459654957210406, phi_a_sw: -0.28303055569371655, dphi_b: -0.9224262479077836, bias: 0.17426001052624898}
      inter_leg: {phi_t_st: 0.1173315036378849, phi_il: 0.4758435047130805, phi_k_st: 0.09302441958622772, phi_a_st: -0.051277964706454376, phi_a_sw: 0.22915633238624525, dphi_b: 0.07448758971020211, dphi_il: -0.058922278846799854, bias: -0.17387407491862605}
      stance_knee: {phi_k_st: 0.4182602764246446, dphi_k_st: 0.2770463070870906, bias: -0.06055440825784473}
      swing_knee: {phi_b: 0.16024714650139385, phi_il: 0.03323860175627157, phi_k_st: -0.14081332502347094, phi_k_sw: 0.25105209899802133, phi_a_st: 0.1363630794313758, dphi_t_st: 0.07579727296745035, dphi_il: -0.021215306918936822, dphi_k_sw: -0.19641499623588732, bias: 0.22012314722330498}
      stance_ankle: {phi_il: 0.05594348511841601, phi_k_st: 0.04665268975122633, phi_k_sw: 0.06101285470229087, phi_a_st: -0.6273847276351379, phi_a_sw: 0.3722712205166118, dphi_t_st: 0.009148219258787942, dphi_a_st: -0.5688354124786924, dphi_a_sw: -0.3154890768984701, DS: 0.03060257984574545, bias: 0.6767742079507743}
      swing_ankle: {phi_k_sw: 0.012606882965251916, phi_a_sw: -0.4849436191696636, dphi_t_st: -0.08946314382695975, dphi_a_sw: -0.5140118797781317, DS: 0.31126649484200025, bias: 0.5781550846349385}

- generation: 4568
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1668032407590762
    learning_rates: {upper_body: 0.9097527172988474, inter_leg: 0.5301885758735336, stance_knee: 1.1464821751293224, swing_knee: 0.4761277178931495, stance_ankle: 0.9661188120644322, swing_ankle: 1.234858731537038}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4378882861520454, phi_t_st: 0.4746238471431499, phi_il: -0.4043266718147081, phi_k_st: -0.2551698933546887, phi_k_sw: -0.4449376484850851, phi_a_st: 0.14962770859099106, phi_a_sw: 0.7096567947864231, dphi_b: 2.169294012000138, bias: 0.3356407828916291}
      inter_leg: {phi_t_st: -0.7629617759981796, phi_il: -1.6820705183953104, phi_k_st: -0.41342939895380826, phi_a_st: 0.5870581269094681, phi_a_sw: 0.25077375840228633, dphi_b: 0.5025569657492458, dphi_il: -0.9877561051955749, bias: 0.9371247696760546}
      stance_knee: {phi_k_st: -3.061706205161441, dphi_k_st: -2.235347945906803, bias: 3.0905459547297185}
      swing_knee: {phi_b: -0.26954652952092906, phi_il: 0.20399595565616802, phi_k_st: 0.15767344481837997, phi_k_sw: -0.24178370254251808, phi_a_st: -0.2693250388614329, dphi_t_st: -0.2353281903351108, dphi_il: -0.3280750102762375, dphi_k_sw: -0.5394806571066486, bias: -0.10222670995100173}
      stance_ankle: {phi_il: 0.3619279505053333, phi_k_st: 0.4299063291043286, phi_k_sw: -1.0306670972543204, phi_a_st: -2.708731910298575, phi_a_sw: 0.6256331294839408, dphi_t_st: 0.6847185409495967, dphi_a_st: -0.7715792261702253, dphi_a_sw: 1.5920592062477439, DS: -0.5184223626000135, bias: 0.21609803046659687}
      swing_ankle: {phi_k_sw: -0.2096839601058998, phi_a_sw: -0.24494518662706122, dphi_t_st: 0.2693495309927096, dphi_a_sw: -0.48664041573602146, DS: -0.2954702254311829, bias: 0.0686391405445766}
    init:
      upper_body: {phi_b: -0.3694396564090075, phi_t_st: 0.19109875558273742, phi_il: -0.22006130221201278, phi_k_st: 0.013121685286386811, phi_k_sw: -0.01931947499141456, phi_a_st: -0.14074338462724512, phi_a_sw: -0.24790670821611854, dphi_b: -0.9235098552345727, bias: 0.1639662820354692}
      inter_leg: {phi_t_st: 0.11988207418276813, phi_il: 0.45719654731853204, phi_k_st: 0.09352896682944824, phi_a_st: -0.05412957682797491, phi_a_sw: 0.24432625370790287, dphi_b: 0.06115781607179066, dphi_il: -0.05284618499775311, bias: -0.1813255934902537}
      stance_knee: {phi_k_st: 0.4143896028805682, dphi_k_st: 0.2351206403862126, bias: -0.09940859716387229}
      swing_knee: {phi_b: 0.16855377674659175, phi_il: 0.03247141103596527, phi_k_st: -0.13311455599613214, phi_k_sw: 0.254538949092299, phi_a_st: 0.1502804275528313, dphi_t_st: 0.08406865199649821, dphi_il: -0.01594508080720311, dphi_k_sw: -0.1943151091270502, bias: 0.2177240481226892}
      stance_ankle: {phi_il: 0.03579958965047487, phi_k_st: 0.04446515674331018, phi_k_sw: -0.008697238521992195, phi_a_st: -0.5786813664754303, phi_a_sw: 0.37553711974087156, dphi_t_st: 0.04147096416688993, dphi_a_st: -0.638474964716028, dphi_a_sw: -0.3489856533542518, DS: 0.01567029009001075, bias: 0.6958232723071456}
      swing_ankle: {phi_k_sw: -0.003422473908233631, phi_a_sw: -0.4999638117329932, dphi_t_st: -0.07336634920260295, dphi_a_sw: -0.5054693574688605, DS: 0.30106191544783056, bias: 0.5866862562034324}

- generation: 4569
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.09850397098638622
    learning_rates: {upper_body: 0.9183978481821763, inter_leg: 0.566194596191391, stance_knee: 1.1856892048969678, swing_knee: 0.493442566063719, stance_ankle: 0.9575646338326875, swing_ankle: 1.2787680146806149}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4201417489459824, phi_t_st: 0.47639639901934444, phi_il: -0.41445312829455827, phi_k_st: -0.24639984316722482, phi_k_sw: -0.4330638464147488, phi_a_st: 0.12029175598163352, phi_a_sw: 0.682169513460985, dphi_b: 2.2345407554490966, bias: 0.3476421699115474}
      inter_leg: {phi_t_st: -0.7625632630137953, phi_il: -1.6826407915614472, phi_k_st: -0.42385483596947693, phi_a_st: 0.604670261763062, phi_a_sw: 0.2756394758255207, dphi_b: 0.47789456223459764, dphi_il: -0.9927070386381013, bias: 0.9457074659371068}
      stance_knee: {phi_k_st: -3.073604839740131, dphi_k_st: -2.2596302921839997, bias: 3.106410301655391}
      swing_knee: {phi_b: -0.25251747924048445, phi_il: 0.1946717308992848, phi_k_st: 0.17097681090454928, phi_k_sw: -0.25159914381982745, phi_a_st: -0.28137755298223577, dphi_t_st: -0.2189152615055283, dphi_il: -0.3207827396355661, dphi_k_sw: -0.5312842846853121, bias: -0.10204522882359772}
      stance_ankle: {phi_il: 0.37930540546082264, phi_k_st: 0.43760234495934286, phi_k_sw: -1.0444724092713482, phi_a_st: -2.704122185370742, phi_a_sw: 0.6510305236604959, dphi_t_st: 0.7071768756004289, dphi_a_st: -0.7585171623176732, dphi_a_sw: 1.5890683180032428, DS: -0.5406919139101589, bias: 0.19219442200701833}
      swing_ankle: {phi_k_sw: -0.19841906093414427, phi_a_sw: -0.22101960642759352, dphi_t_st: 0.2966059201305232, dphi_a_sw: -0.47522482040001374, DS: -0.28123425641161454, bias: 0.08871975725031844}
    init:
      upper_body: {phi_b: -0.3964271606850427, phi_t_st: 0.17738353034372362, phi_il: -0.21517291098784336, phi_k_st: 0.04378406109754202, phi_k_sw: -0.03492580213722777, phi_a_st: -0.14355133843902007, phi_a_sw: -0.21986604326645146, dphi_b: -0.9451257534900311, bias: 0.1589901173494907}
      inter_leg: {phi_t_st: 0.1197354417615118, phi_il: 0.4640960288396757, phi_k_st: 0.09301305958295027, phi_a_st: -0.01035551103932739, phi_a_sw: 0.233969626898114, dphi_b: 0.07263071424583502, dphi_il: -0.02660742764722401, bias: -0.18831883037687272}
      stance_knee: {phi_k_st: 0.3994365726103935, dphi_k_st: 0.21519173200070385, bias: -0.06981291013759465}
      swing_knee: {phi_b: 0.15591444889127776, phi_il: 0.035689536019903316, phi_k_st: -0.12642565577188064, phi_k_sw: 0.2649812812213431, phi_a_st: 0.14448540632010567, dphi_t_st: 0.05477320440403082, dphi_il: -0.008596763507778316, dphi_k_sw: -0.2016179109359612, bias: 0.21634748926163525}
      stance_ankle: {phi_il: 0.06178275149108676, phi_k_st: 0.07072915297508628, phi_k_sw: -0.013899477455318438, phi_a_st: -0.5800617908187642, phi_a_sw: 0.3889491948342287, dphi_t_st: 0.04235303094398033, dphi_a_st: -0.6099401089021601, dphi_a_sw: -0.3315965796814244, DS: 0.02454457226687245, bias: 0.6591393671489607}
      swing_ankle: {phi_k_sw: -0.03256994001140476, phi_a_sw: -0.49608616088617213, dphi_t_st: -0.07572634546136356, dphi_a_sw: -0.45303249786245714, DS: 0.33915080690396004, bias: 0.5975254014891418}

- generation: 4570
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.14898733546836085
    learning_rates: {upper_body: 0.9178686258395344, inter_leg: 0.5517369979908897, stance_knee: 1.143417655191225, swing_knee: 0.49041746716707496, stance_ankle: 0.9695450130519658, swing_ankle: 1.3012001989747004}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4200674188214018, phi_t_st: 0.4673890693891009, phi_il: -0.42130297637420305, phi_k_st: -0.25715590655692866, phi_k_sw: -0.4278476986165401, phi_a_st: 0.12785485732117557, phi_a_sw: 0.6830386217063228, dphi_b: 2.1629327462603953, bias: 0.3441328703616742}
      inter_leg: {phi_t_st: -0.760195535263495, phi_il: -1.68883816126025, phi_k_st: -0.4208295790536906, phi_a_st: 0.5972848112907865, phi_a_sw: 0.26847751713645734, dphi_b: 0.4647584907555298, dphi_il: -0.9928295096775049, bias: 0.9360761038116332}
      stance_knee: {phi_k_st: -3.0997025228022257, dphi_k_st: -2.2647245132498743, bias: 3.1049061840477585}
      swing_knee: {phi_b: -0.26440685020090354, phi_il: 0.19331998904384487, phi_k_st: 0.16393534949620447, phi_k_sw: -0.24902643917882786, phi_a_st: -0.27952077107335244, dphi_t_st: -0.23149130557289532, dphi_il: -0.33251769231043865, dphi_k_sw: -0.5423958915639054, bias: -0.1002040391210226}
      stance_ankle: {phi_il: 0.36082610476258287, phi_k_st: 0.4548371582930122, phi_k_sw: -1.0337514676580708, phi_a_st: -2.6938779066827427, phi_a_sw: 0.650858565109952, dphi_t_st: 0.7253905590859766, dphi_a_st: -0.7590079959427056, dphi_a_sw: 1.5857466349599805, DS: -0.5361949737958128, bias: 0.19982320150090976}
      swing_ankle: {phi_k_sw: -0.204562869290569, phi_a_sw: -0.272265448580459, dphi_t_st: 0.29244563331352585, dphi_a_sw: -0.47688379166241823, DS: -0.30446623126328853, bias: 0.0862763569118087}
    init:
      upper_body: {phi_b: -0.40253630143785285, phi_t_st: 0.18119168428135404, phi_il: -0.22059021871944615, phi_k_st: 0.027303313478695142, phi_k_sw: -0.03827946687186398, phi_a_st: -0.13716805776514204, phi_a_sw: -0.22753826179565423, dphi_b: -0.9421369708871441, bias: 0.16352028341948582}
      inter_leg: {phi_t_st: 0.11335440862316631, phi_il: 0.4492257009986205, phi_k_st: 0.09966626919232015, phi_a_st: -0.052847444073601535, phi_a_sw: 0.23880699054367466, dphi_b: 0.09378462260824846, dphi_il: -0.03208536411838838, bias: -0.17014970335109414}
      stance_knee: {phi_k_st: 0.3728354184052801, dphi_k_st: 0.21028594480955612, bias: -0.0574588891601444}
      swing_knee: {phi_b: 0.15357175945336313, phi_il: 0.03338044895605136, phi_k_st: -0.14525678563180966, phi_k_sw: 0.26515926602826817, phi_a_st: 0.15162852781155067, dphi_t_st: 0.07224444034997313, dphi_il: -0.02048265015471466, dphi_k_sw: -0.19928406863071538, bias: 0.22348899122583332}
      stance_ankle: {phi_il: 0.051827465249319, phi_k_st: 0.01255516182768207, phi_k_sw: -0.00599273363389405, phi_a_st: -0.564015525834619, phi_a_sw: 0.3773230638006257, dphi_t_st: 0.023585564171097785, dphi_a_st: -0.6155079012751812, dphi_a_sw: -0.3379729787237562, DS: 0.033354523833567455, bias: 0.6696128161126647}
      swing_ankle: {phi_k_sw: 0.019841799425511866, phi_a_sw: -0.4963686337435257, dphi_t_st: -0.06798053313577528, dphi_a_sw: -0.5273527720734456, DS: 0.3111065797640486, bias: 0.5847330999822232}

- generation: 4571
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.2002092804287809
    learning_rates: {upper_body: 0.9222284083184897, inter_leg: 0.5386034593079411, stance_knee: 1.1299201180625595, swing_knee: 0.4947191549432535, stance_ankle: 0.9805050052422063, swing_ankle: 1.2443370236328668}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4436773647709888, phi_t_st: 0.4613873066670031, phi_il: -0.4182295065867827, phi_k_st: -0.24414226612828593, phi_k_sw: -0.4432417501165009, phi_a_st: 0.12367608267771908, phi_a_sw: 0.7092720393158621, dphi_b: 2.1660970750936674, bias: 0.328750892143108}
      inter_leg: {phi_t_st: -0.7639379467092765, phi_il: -1.6948946599903931, phi_k_st: -0.4056523311273064, phi_a_st: 0.5966433999076209, phi_a_sw: 0.2583296977621495, dphi_b: 0.4830512728910981, dphi_il: -0.9950447260756374, bias: 0.944745206422985}
      stance_knee: {phi_k_st: -3.0860819849726475, dphi_k_st: -2.245848603013731, bias: 3.1039762948726}
      swing_knee: {phi_b: -0.2630217932870311, phi_il: 0.19974979458168746, phi_k_st: 0.15350892641005834, phi_k_sw: -0.24816273299762856, phi_a_st: -0.27983593601147905, dphi_t_st: -0.23948630978062566, dphi_il: -0.3302157509845685, dphi_k_sw: -0.5377961984737506, bias: -0.0948485507828646}
      stance_ankle: {phi_il: 0.35725394912171454, phi_k_st: 0.4242925214289756, phi_k_sw: -1.0323757716694177, phi_a_st: -2.7077226453033982, phi_a_sw: 0.6384758560728703, dphi_t_st: 0.754357259569093, dphi_a_st: -0.7604734657037472, dphi_a_sw: 1.6164592381571008, DS: -0.5265310540273698, bias: 0.19560826904700662}
      swing_ankle: {phi_k_sw: -0.1884944756935519, phi_a_sw: -0.2688948948427829, dphi_t_st: 0.2872029219585418, dphi_a_sw: -0.5230910079695076, DS: -0.29279668607601744, bias: 0.09019743558853868}
    init:
      upper_body: {phi_b: -0.4067343464431703, phi_t_st: 0.18537036780001293, phi_il: -0.21055807886033998, phi_k_st: 0.03350098498936466, phi_k_sw: -0.017294593689901033, phi_a_st: -0.16103093291903955, phi_a_sw: -0.2310665651209595, dphi_b: -0.9305593641854548, bias: 0.15096062467149246}
      inter_leg: {phi_t_st: 0.1204220848435357, phi_il: 0.46924473494884494, phi_k_st: 0.10535589659946287, phi_a_st: -0.04809344134630532, phi_a_sw: 0.23081620694139843, dphi_b: 0.08740506930241768, dphi_il: -0.032171786717655255, bias: -0.1745986629606331}
      stance_knee: {phi_k_st: 0.3919430817245324, dphi_k_st: 0.25163890089699303, bias: -0.028072998329569516}
      swing_knee: {phi_b: 0.1365046054986973, phi_il: 0.04426043120881655, phi_k_st: -0.13537527341257496, phi_k_sw: 0.2564792043917351, phi_a_st: 0.1309354249224881, dphi_t_st: 0.06958463133111732, dphi_il: -0.02129790415199843, dphi_k_sw: -0.20825843761748503, bias: 0.22186984317683572}
      stance_ankle: {phi_il: 0.04734781122488517, phi_k_st: 0.04356776333252301, phi_k_sw: 0.002199780754254385, phi_a_st: -0.5952666298908734, phi_a_sw: 0.33939239100968854, dphi_t_st: 0.023624282374087237, dphi_a_st: -0.6200704260197833, dphi_a_sw: -0.30517891845122247, DS: 0.021264342244993326, bias: 0.6861022037694106}
      swing_ankle: {phi_k_sw: 0.0027506451169695394, phi_a_sw: -0.5041277396749819, dphi_t_st: -0.05872407858026424, dphi_a_sw: -0.517978519732033, DS: 0.30243033831034466, bias: 0.6877431129233093}

- generation: 4572
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.1489560665063141
    learning_rates: {upper_body: 0.8899079043758497, inter_leg: 0.5505325916170822, stance_knee: 1.1104004628067177, swing_knee: 0.4862800546735455, stance_ankle: 0.9740013844663478, swing_ankle: 1.2832978309120349}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4689024622857088, phi_t_st: 0.46479509130721763, phi_il: -0.43642795252445854, phi_k_st: -0.2694327397569706, phi_k_sw: -0.4387028958277757, phi_a_st: 0.11402238355457704, phi_a_sw: 0.6962099111832725, dphi_b: 2.1750494962784197, bias: 0.3563483034308576}
      inter_leg: {phi_t_st: -0.7647234492921892, phi_il: -1.6875351259232005, phi_k_st: -0.41258258047449387, phi_a_st: 0.5838670129438686, phi_a_sw: 0.24844245081267052, dphi_b: 0.48061213522483276, dphi_il: -0.9896826806968, bias: 0.9365635869097997}
      stance_knee: {phi_k_st: -3.0826606414609934, dphi_k_st: -2.237854331829236, bias: 3.116528595813377}
      swing_knee: {phi_b: -0.26705825763743835, phi_il: 0.19480060846762634, phi_k_st: 0.163611344072549, phi_k_sw: -0.25271309338251335, phi_a_st: -0.28133969183465374, dphi_t_st: -0.23818785428552863, dphi_il: -0.32055441772084176, dphi_k_sw: -0.5488639064002556, bias: -0.10394326190560632}
      stance_ankle: {phi_il: 0.36425925888608124, phi_k_st: 0.4276255996442567, phi_k_sw: -1.0291674013089862, phi_a_st: -2.697305651027336, phi_a_sw: 0.634428327977729, dphi_t_st: 0.7521086926358667, dphi_a_st: -0.7985538725303334, dphi_a_sw: 1.559688212239871, DS: -0.5377685277907185, bias: 0.19992016678031274}
      swing_ankle: {phi_k_sw: -0.17119627958958322, phi_a_sw: -0.2627795145438949, dphi_t_st: 0.26450550122794864, dphi_a_sw: -0.4993385463501171, DS: -0.29269108932576815, bias: 0.09328887433277573}
    init:
      upper_body: {phi_b: -0.3469264591228374, phi_t_st: 0.19604808449149816, phi_il: -0.18643780436703525, phi_k_st: 0.0200344531233397, phi_k_sw: -0.018637533002183126, phi_a_st: -0.14818737221852765, phi_a_sw: -0.2268404402384392, dphi_b: -0.9233393344926701, bias: 0.18195501346294865}
      inter_leg: {phi_t_st: 0.11201917456305903, phi_il: 0.45141393688182774, phi_k_st: 0.09853546011341523, phi_a_st: -0.017934112639869392, phi_a_sw: 0.2514290937534642, dphi_b: 0.0890317020958057, dphi_il: -0.026859162309255436, bias: -0.17282123147392964}
      stance_knee: {phi_k_st: 0.3645811501863821, dphi_k_st: 0.2284946886487326, bias: -0.055453362045912516}
      swing_knee: {phi_b: 0.17466323099229675, phi_il: 0.031223164946502846, phi_k_st: -0.13048979379634407, phi_k_sw: 0.2542889334224959, phi_a_st: 0.14999846622884375, dphi_t_st: 0.0653480101398346, dphi_il: 0.00858966673772855, dphi_k_sw: -0.20355748203340168, bias: 0.2179091417340126}
      stance_ankle: {phi_il: 0.038551242007491236, phi_k_st: 0.021804097009423706, phi_k_sw: -0.0004203433609145861, phi_a_st: -0.590789209970192, phi_a_sw: 0.3563421136077698, dphi_t_st: 0.02184687849576151, dphi_a_st: -0.6260530848423679, dphi_a_sw: -0.31180546490486555, DS: 0.02670728330551799, bias: 0.6955304466659376}
      swing_ankle: {phi_k_sw: 0.02012101971699218, phi_a_sw: -0.5164116294286908, dphi_t_st: -0.06235891280379541, dphi_a_sw: -0.5369542829738595, DS: 0.3164698315494152, bias: 0.690342996523572}

- generation: 4573
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.13172419847736733
    learning_rates: {upper_body: 0.8854456767319737, inter_leg: 0.5344435038207859, stance_knee: 1.1181573697997422, swing_knee: 0.4744416937759122, stance_ankle: 0.9728448027359679, swing_ankle: 1.2863894159868159}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4642377341716977, phi_t_st: 0.4648053650524345, phi_il: -0.4063145572028505, phi_k_st: -0.2716811053469797, phi_k_sw: -0.4451520491145372, phi_a_st: 0.17774460139869067, phi_a_sw: 0.6640937327201127, dphi_b: 2.206885559326432, bias: 0.35813717875410234}
      inter_leg: {phi_t_st: -0.7568655273767484, phi_il: -1.6877760904760204, phi_k_st: -0.4066874215651538, phi_a_st: 0.5842392567750773, phi_a_sw: 0.25496920704942083, dphi_b: 0.5047169290319413, dphi_il: -0.98909387983173, bias: 0.9380502430902223}
      stance_knee: {phi_k_st: -3.1001759214428706, dphi_k_st: -2.2491904554264135, bias: 3.1195772554700674}
      swing_knee: {phi_b: -0.27033238702195234, phi_il: 0.18981713202605457, phi_k_st: 0.15494402451665207, phi_k_sw: -0.24408629762989892, phi_a_st: -0.27265213354424567, dphi_t_st: -0.22733621511052518, dphi_il: -0.32498928979443376, dphi_k_sw: -0.5351896811713263, bias: -0.10510914657890719}
      stance_ankle: {phi_il: 0.3138001340573767, phi_k_st: 0.42341962098360764, phi_k_sw: -1.0289410978192315, phi_a_st: -2.7025731749214508, phi_a_sw: 0.6461599397502286, dphi_t_st: 0.6751401522410206, dphi_a_st: -0.7899577197943926, dphi_a_sw: 1.5705280552035918, DS: -0.5306664803684268, bias: 0.20581096513946393}
      swing_ankle: {phi_k_sw: -0.19790669572431732, phi_a_sw: -0.20765826179275754, dphi_t_st: 0.3003258591667311, dphi_a_sw: -0.49026774357478675, DS: -0.3004049674294032, bias: 0.07392997709561573}
    init:
      upper_body: {phi_b: -0.32607048870247646, phi_t_st: 0.17479448397633568, phi_il: -0.1844301398908886, phi_k_st: 0.013290202995248, phi_k_sw: -0.020929137862123647, phi_a_st: -0.10304092596155365, phi_a_sw: -0.23607124400908028, dphi_b: -0.9192178692020478, bias: 0.18104182513880926}
      inter_leg: {phi_t_st: 0.12793414026230293, phi_il: 0.4481836591683224, phi_k_st: 0.08839353136951761, phi_a_st: -0.01628875341140995, phi_a_sw: 0.23421311630643873, dphi_b: 0.09190393584237373, dphi_il: -0.024435159808691695, bias: -0.18144951528653658}
      stance_knee: {phi_k_st: 0.3827939193545905, dphi_k_st: 0.2441617650530175, bias: -0.05782468151934504}
      swing_knee: {phi_b: 0.24372365693787662, phi_il: 0.03404367086308753, phi_k_st: -0.13247900744428304, phi_k_sw: 0.2746598136382863, phi_a_st: 0.13145863208467268, dphi_t_st: 0.059094047240010536, dphi_il: 0.022110583848552075, dphi_k_sw: -0.1934999636294343, bias: 0.22499917517595786}
      stance_ankle: {phi_il: 0.054148834581639105, phi_k_st: 0.025559516495484134, phi_k_sw: 0.0778294863738038, phi_a_st: -0.6056052390288379, phi_a_sw: 0.34518477511137025, dphi_t_st: 0.02544602424883749, dphi_a_st: -0.6173136106288616, dphi_a_sw: -0.3020625435515842, DS: 0.029119837589715293, bias: 0.7037686079214918}
      swing_ankle: {phi_k_sw: -0.017501857412472017, phi_a_sw: -0.48284333348564085, dphi_t_st: -0.07065981700860652, dphi_a_sw: -0.5158720040808606, DS: 0.307935025010752, bias: 0.5793403122658316}

- generation: 4574
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.18918874389733104
    learning_rates: {upper_body: 0.893361803882876, inter_leg: 0.5393216150968235, stance_knee: 1.1832375258292642, swing_knee: 0.4802432990475081, stance_ankle: 0.9410255487992062, swing_ankle: 1.290787054336601}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.460694280075493, phi_t_st: 0.46250094780462697, phi_il: -0.44607437356879753, phi_k_st: -0.2764679930975, phi_k_sw: -0.44841398119440273, phi_a_st: 0.11517371091596638, phi_a_sw: 0.6915485542225493, dphi_b: 2.173938764529409, bias: 0.3627686761894231}
      inter_leg: {phi_t_st: -0.7630422702017926, phi_il: -1.695457726129826, phi_k_st: -0.41840429419851183, phi_a_st: 0.5997698447800579, phi_a_sw: 0.2553804154313975, dphi_b: 0.4783243701444971, dphi_il: -0.9986311776156838, bias: 0.934936360553915}
      stance_knee: {phi_k_st: -3.0660626005526557, dphi_k_st: -2.240773261345591, bias: 3.1252387846705254}
      swing_knee: {phi_b: -0.2628380163894373, phi_il: 0.19284166752375947, phi_k_st: 0.15784705600408777, phi_k_sw: -0.24749808605173218, phi_a_st: -0.2722863914369686, dphi_t_st: -0.2200276943619117, dphi_il: -0.33170183875398257, dphi_k_sw: -0.5382402697142585, bias: -0.09313283408079354}
      stance_ankle: {phi_il: 0.3674058349888882, phi_k_st: 0.4238136122877539, phi_k_sw: -1.0102681686866022, phi_a_st: -2.708434306861999, phi_a_sw: 0.6321372049893389, dphi_t_st: 0.7465262700212967, dphi_a_st: -0.7995530305830314, dphi_a_sw: 1.5663501339385995, DS: -0.5516363130561964, bias: 0.18996615737089048}
      swing_ankle: {phi_k_sw: -0.17841344338255483, phi_a_sw: -0.2649354167064463, dphi_t_st: 0.27530493478928675, dphi_a_sw: -0.4930195590866888, DS: -0.26963963078900804, bias: 0.10322777934658313}
    init:
      upper_body: {phi_b: -0.34561313594731835, phi_t_st: 0.2042302883497421, phi_il: -0.18907717852764383, phi_k_st: 0.017579233006443137, phi_k_sw: -0.013157152089735929, phi_a_st: -0.14683911312826936, phi_a_sw: -0.21847610840294282, dphi_b: -0.9148584301470913, bias: 0.18800300285080965}
      inter_leg: {phi_t_st: 0.10949083116487957, phi_il: 0.4481441862041176, phi_k_st: 0.09373650130943445, phi_a_st: -0.048547383312844514, phi_a_sw: 0.22586147777089427, dphi_b: 0.0962708549630647, dphi_il: -0.04725451519769391, bias: -0.17190359690310036}
      stance_knee: {phi_k_st: 0.40498964005881394, dphi_k_st: 0.22656522002822505, bias: -0.07086722659940137}
      swing_knee: {phi_b: 0.16123124026459282, phi_il: 0.027623632684388166, phi_k_st: -0.14186285416804675, phi_k_sw: 0.25769534703811, phi_a_st: 0.15224404514424128, dphi_t_st: 0.06351373747337455, dphi_il: 0.01894365866597811, dphi_k_sw: -0.19141491239294633, bias: 0.22771551898775594}
      stance_ankle: {phi_il: 0.03858937514275367, phi_k_st: 0.030025131741956586, phi_k_sw: 0.06704189389632959, phi_a_st: -0.5975031408606398, phi_a_sw: 0.3547745311243636, dphi_t_st: 0.015042250700103125, dphi_a_st: -0.6176305725548662, dphi_a_sw: -0.3195023113005688, DS: 0.010310698339281445, bias: 0.6938015513716714}
      swing_ankle: {phi_k_sw: 0.017680656063137633, phi_a_sw: -0.5139227200703215, dphi_t_st: -0.06716161244337208, dphi_a_sw: -0.4310004057755962, DS: 0.3260303011427678, bias: 0.7029113208414882}

- generation: 4575
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.27145341197916784
    learning_rates: {upper_body: 0.9095701814469964, inter_leg: 0.5433019921146323, stance_knee: 1.1265680304277474, swing_knee: 0.4732067718689097, stance_ankle: 0.9748012484480413, swing_ankle: 1.2782372160785942}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4304861381702012, phi_t_st: 0.4955854867516212, phi_il: -0.4385216434618062, phi_k_st: -0.2150233863809251, phi_k_sw: -0.4371573459997088, phi_a_st: 0.156978791413612, phi_a_sw: 0.6417433727028257, dphi_b: 2.2556547133713147, bias: 0.37788507716588016}
      inter_leg: {phi_t_st: -0.7740952614106508, phi_il: -1.6854693192040824, phi_k_st: -0.413720514150224, phi_a_st: 0.5656776170196159, phi_a_sw: 0.2756773228367341, dphi_b: 0.49403178316441854, dphi_il: -0.9969464756393295, bias: 0.9262852319859544}
      stance_knee: {phi_k_st: -3.1084869720412214, dphi_k_st: -2.2412825673996006, bias: 3.1427799252192004}
      swing_knee: {phi_b: -0.2615909358031199, phi_il: 0.1896980601404424, phi_k_st: 0.15947590359105965, phi_k_sw: -0.25624099108114706, phi_a_st: -0.28013970078705025, dphi_t_st: -0.22200736917783573, dphi_il: -0.32910584733215886, dphi_k_sw: -0.5331186149371452, bias: -0.09435744298437292}
      stance_ankle: {phi_il: 0.364425139202963, phi_k_st: 0.4429601941958745, phi_k_sw: -1.0569178280814733, phi_a_st: -2.7064518002721787, phi_a_sw: 0.6395235030900632, dphi_t_st: 0.7483846977041869, dphi_a_st: -0.7466350095080851, dphi_a_sw: 1.573110723481336, DS: -0.5590621241843924, bias: 0.19596080868122676}
      swing_ankle: {phi_k_sw: -0.18965026082386488, phi_a_sw: -0.260773132624337, dphi_t_st: 0.2616303798636727, dphi_a_sw: -0.49707197033547545, DS: -0.285854806318071, bias: 0.09678671046941122}
    init:
      upper_body: {phi_b: -0.40941029964162146, phi_t_st: 0.19231187473267988, phi_il: -0.20811785975311142, phi_k_st: 0.03871870265518493, phi_k_sw: -0.01966538769271045, phi_a_st: -0.12008956652961511, phi_a_sw: -0.213064986440122, dphi_b: -0.9155596171629402, bias: 0.1477108790403925}
      inter_leg: {phi_t_st: 0.12754072770477207, phi_il: 0.466631463299502, phi_k_st: 0.08902191519898445, phi_a_st: -0.044815904998086534, phi_a_sw: 0.23149266726556048, dphi_b: 0.08282320865094278, dphi_il: -0.04810416528733261, bias: -0.16989673100114266}
      stance_knee: {phi_k_st: 0.43597365088999673, dphi_k_st: 0.22060538787081185, bias: -0.06293828858250465}
      swing_knee: {phi_b: 0.15165083542611937, phi_il: 0.032389623291097215, phi_k_st: -0.13874219396455612, phi_k_sw: 0.2726099955475992, phi_a_st: 0.15882058818640557, dphi_t_st: 0.05972568331655083, dphi_il: 0.024989412145381557, dphi_k_sw: -0.19132330513181184, bias: 0.2226563082872286}
      stance_ankle: {phi_il: 0.03368383071261097, phi_k_st: 0.02561286524201125, phi_k_sw: -0.01314182592779456, phi_a_st: -0.5837414301828914, phi_a_sw: 0.33987422358978636, dphi_t_st: 0.04234308204710482, dphi_a_st: -0.6391315051947093, dphi_a_sw: -0.29170823576704796, DS: 0.021114926215869183, bias: 0.7092206389049751}
      swing_ankle: {phi_k_sw: -0.029119759061460356, phi_a_sw: -0.4944114554152713, dphi_t_st: -0.041827254073132675, dphi_a_sw: -0.5419518238889677, DS: 0.35652198340207986, bias: 0.5789532080316325}

- generation: 4576
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.25558084760791516
    learning_rates: {upper_body: 0.9110571367452531, inter_leg: 0.5458762598956484, stance_knee: 1.1453252631481423, swing_knee: 0.46941986221639365, stance_ankle: 0.98200918810063, swing_ankle: 1.2425950949785292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4432362533867535, phi_t_st: 0.4642370069041683, phi_il: -0.44737741421698995, phi_k_st: -0.2562330857137257, phi_k_sw: -0.42066736334842975, phi_a_st: 0.13387292088650188, phi_a_sw: 0.7087924277618067, dphi_b: 2.240515497716168, bias: 0.3537561737847475}
      inter_leg: {phi_t_st: -0.7648954984590941, phi_il: -1.6901631785389657, phi_k_st: -0.40882133486286715, phi_a_st: 0.5932614760688172, phi_a_sw: 0.27596651576949444, dphi_b: 0.5007958948041806, dphi_il: -0.9887226309001518, bias: 0.93368419061941}
      stance_knee: {phi_k_st: -3.0613814352336335, dphi_k_st: -2.272091830943171, bias: 3.0861337003868194}
      swing_knee: {phi_b: -0.25955654110268206, phi_il: 0.19350289805655493, phi_k_st: 0.16137560329318187, phi_k_sw: -0.25250459338064934, phi_a_st: -0.2735761093357905, dphi_t_st: -0.21755103788051333, dphi_il: -0.31484713946670223, dphi_k_sw: -0.5392749599600416, bias: -0.1078888945126655}
      stance_ankle: {phi_il: 0.3014488078730729, phi_k_st: 0.46444111221447454, phi_k_sw: -1.0494857795739205, phi_a_st: -2.6625352388470525, phi_a_sw: 0.6372876809730288, dphi_t_st: 0.7570192347192309, dphi_a_st: -0.7912795575347839, dphi_a_sw: 1.597514622231214, DS: -0.5376916620868708, bias: 0.19909130576887252}
      swing_ankle: {phi_k_sw: -0.21284945697292165, phi_a_sw: -0.2518439626147747, dphi_t_st: 0.29084422885989586, dphi_a_sw: -0.4934186151368767, DS: -0.30644131514040207, bias: 0.07508244074711358}
    init:
      upper_body: {phi_b: -0.4043129079027161, phi_t_st: 0.16233647644756902, phi_il: -0.24225166891333733, phi_k_st: 0.04114440023390486, phi_k_sw: -0.004339394386087947, phi_a_st: -0.15026366364296928, phi_a_sw: -0.2259292967570475, dphi_b: -0.8940786139513989, bias: 0.15896462577147885}
      inter_leg: {phi_t_st: 0.11879267579376626, phi_il: 0.4703750255013677, phi_k_st: 0.09667895862912065, phi_a_st: -0.03961616539483695, phi_a_sw: 0.237684240701051, dphi_b: 0.09182411571060002, dphi_il: -0.0769489081291819, bias: -0.1692356878308007}
      stance_knee: {phi_k_st: 0.4096259136277628, dphi_k_st: 0.24547400978118478, bias: -0.06128789060019715}
      swing_knee: {phi_b: 0.16663939725225183, phi_il: 0.01967328073589275, phi_k_st: -0.13841266924969348, phi_k_sw: 0.27467874280384696, phi_a_st: 0.1425770650526251, dphi_t_st: 0.0707605908199627, dphi_il: 0.007144775789106852, dphi_k_sw: -0.19492845551215401, bias: 0.22707989741809717}
      stance_ankle: {phi_il: 0.07387407049622136, phi_k_st: 0.05882512689157068, phi_k_sw: 0.0027107004796283586, phi_a_st: -0.6375311640644198, phi_a_sw: 0.40078729702027077, dphi_t_st: 0.01646026637073946, dphi_a_st: -0.6110009882335828, dphi_a_sw: -0.33541661432252007, DS: 0.018344986465802057, bias: 0.6554197211123866}
      swing_ankle: {phi_k_sw: -0.008764632515932715, phi_a_sw: -0.49083613779853463, dphi_t_st: -0.09486931443652868, dphi_a_sw: -0.47580984757594696, DS: 0.34148773514880554, bias: 0.5554666874696043}

- generation: 4577
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: custom
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.25558084760791516
    learning_rates: {upper_body: 0.9110571367452531, inter_leg: 0.5458762598956484, stance_knee: 1.1453252631481423, swing_knee: 0.46941986221639365, stance_ankle: 0.98200918810063, swing_ankle: 1.2425950949785292}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.4432362533867535, phi_t_st: 0.4642370069041683, phi_il: -0.44737741421698995, phi_k_st: -0.2562330857137257, phi_k_sw: -0.42066736334842975, phi_a_st: 0.13387292088650188, phi_a_sw: 0.7087924277618067, dphi_b: 2.240515497716168, bias: 0.3537561737847475}
      inter_leg: {phi_t_st: -0.7648954984590941, phi_il: -1.6901631785389657, phi_k_st: -0.40882133486286715, phi_a_st: 0.5932614760688172, phi_a_sw: 0.27596651576949444, dphi_b: 0.5007958948041806, dphi_il: -0.9887226309001518, bias: 0.93368419061941}
      stance_knee: {phi_k_st: -3.0613814352336335, dphi_k_st: -2.272091830943171, bias: 3.0861337003868194}
      swing_knee: {phi_b: -0.25955654110268206, phi_il: 0.19350289805655493, phi_k_st: 0.16137560329318187, phi_k_sw: -0.25250459338064934, phi_a_st: -0.2735761093357905, dphi_t_st: -0.21755103788051333, dphi_il: -0.31484713946670223, dphi_k_sw: -0.5392749599600416, bias: -0.1078888945126655}
      stance_ankle: {phi_il: 0.3014488078730729, phi_k_st: 0.46444111221447454, phi_k_sw: -1.0494857795739205, phi_a_st: -2.6625352388470525, phi_a_sw: 0.6372876809730288, dphi_t_st: 0.7570192347192309, dphi_a_st: -0.7912795575347839, dphi_a_sw: 1.597514622231214, DS: -0.5376916620868708, bias: 0.19909130576887252}
      swing_ankle: {phi_k_sw: -0.21284945697292165, phi_a_sw: -0.2518439626147747, dphi_t_st: 0.29084422885989586, dphi_a_sw: -0.4934186151368767, DS: -0.30644131514040207, bias: 0.07508244074711358}
    init:
      upper_body: {phi_b: -0.4043129079027161, phi_t_st: 0.16233647644756902, phi_il: -0.24225166891333733, phi_k_st: 0.04114440023390486, phi_k_sw: -0.004339394386087947, phi_a_st: -0.15026366364296928, phi_a_sw: -0.2259292967570475, dphi_b: -0.8940786139513989, bias: 0.15896462577147885}
      inter_leg: {phi_t_st: 0.11879267579376626, phi_il: 0.4703750255013677, phi_k_st: 0.09667895862912065, phi_a_st: -0.03961616539483695, phi_a_sw: 0.237684240701051, dphi_b: 0.09182411571060002, dphi_il: -0.0769489081291819, bias: -0.1692356878308007}
      stance_knee: {phi_k_st: 0.4096259136277628, dphi_k_st: 0.24547400978118478, bias: -0.06128789060019715}
      swing_knee: {phi_b: 0.16663939725225183, phi_il: 0.01967328073589275, phi_k_st: -0.13841266924969348, phi_k_sw: 0.27467874280384696, phi_a_st: 0.1425770650526251, dphi_t_st: 0.0707605908199627, dphi_il: 0.007144775789106852, dphi_k_sw: -0.19492845551215401, bias: 0.22707989741809717}
      stance_ankle: {phi_il: 0.07387407049622136, phi_k_st: 0.05882512689157068, phi_k_sw: 0.0027107004796283586, phi_a_st: -0.6375311640644198, phi_a_sw: 0.40078729702027077, dphi_t_st: 0.01646026637073946, dphi_a_st: -0.6110009882335828, dphi_a_sw: -0.33541661432252007, DS: 0.018344986465802057, bias: 0.6554197211123866}
      swing_ankle: {phi_k_sw: -0.008764632515932715, phi_a_sw: -0.49083613779853463, dphi_t_st: -0.09486931443652868, dphi_a_sw: -0.47580984757594696, DS: 0.34148773514880554, bias: 0.5554666874696043}

