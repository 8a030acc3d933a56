# tournament candidates: the best of each of the stage's last generations
- generation: 480
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8424937352219497
    learning_rates: {upper_body: 0.06074012206001776, inter_leg: 0.06651118186822266, stance_knee: 0.11621755597792488, swing_knee: 0.05275653747848583, stance_ankle: 0.09633301625005243, swing_ankle: 0.27483177397821723}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6392914702005887, dphi_b: 0.7139963239663661, bias: 0.6672708478413119}
      inter_leg: {phi_il: -2.0763630803404567, dphi_il: 0.004464128355553247, bias: 0.6502689020490239}
      stance_knee: {phi_k_st: -2.4895538603099743, dphi_k_st: -2.8480622924061962, bias: 2.5539003535708913}
      swing_knee: {phi_k_sw: 0.055791726125069344, dphi_k_sw: -0.002724414086575101, bias: 0.03265332081119505}
      stance_ankle: {phi_a_st: -2.3188109469239486, dphi_a_st: -0.0347049218492284, bias: -1.1445180412074665}
      swing_ankle: {phi_a_sw: -0.6904472319176624, dphi_a_sw: -0.2073399528504171, bias: 0.0804644263802962}
    init:
      upper_body: {phi_b: 0.1703326555336828, dphi_b: 0.044327669878245636, bias: 0.026160524031589683}
      inter_leg: {phi_il: -0.2661795396551444, dphi_il: 0.29746960828198565, bias: 0.44448511883748576}
      stance_knee: {phi_k_st: -0.09001049772811699, dphi_k_st: -0.8878368519831094, bias: -0.023717579274996563}
      swing_knee: {phi_k_sw: -0.29321241166986756, dphi_k_sw: -0.22855357691836278, bias: 0.12404476567616304}
      stance_ankle: {phi_a_st: -0.07326054004507443, dphi_a_st: -0.16425053375824294, bias: 0.4013458951488363}
      swing_ankle: {phi_a_sw: -0.11667516013698376, dphi_a_sw: -0.2458505816120931, bias: 0.016347859031696756}

- generation: 481
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9965020085249028
    learning_rates: {upper_body: 0.048692359842558985, inter_leg: 0.14282331696012862, stance_knee: 0.18880372265871212, swing_knee: 0.29294326781524094, stance_ankle: 0.012559878913303294, swing_ankle: 0.2842807409196551}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6390403822255275, dphi_b: 0.6895918566776478, bias: 0.6645064197791302}
      inter_leg: {phi_il: -2.0807056260385113, dphi_il: -0.006852176607450253, bias: 0.6460882174147493}
      stance_knee: {phi_k_st: -2.4952158301716443, dphi_k_st: -2.8533886477002035, bias: 2.6260051451199127}
      swing_knee: {phi_k_sw: 0.05532421968808339, dphi_k_sw: -0.008883167533486187, bias: 0.04712126002462351}
      stance_ankle: {phi_a_st: -2.3193970622456335, dphi_a_st: -0.029884938151170954, bias: -1.0664959379595662}
      swing_ankle: {phi_a_sw: -0.7267058686804366, dphi_a_sw: -0.21740694247160008, bias: 0.07285217106233859}
    init:
      upper_body: {phi_b: 0.17113949023769298, dphi_b: -0.05857050865355602, bias: 0.023858670711247306}
      inter_leg: {phi_il: -0.2722013552289888, dphi_il: 0.3637408588318562, bias: 0.41996837763028816}
      stance_knee: {phi_k_st: -0.07516041006585697, dphi_k_st: -0.8966319198588524, bias: -0.02810471503952148}
      swing_knee: {phi_k_sw: -0.3156875765560439, dphi_k_sw: -0.20903395638495206, bias: 0.0811501257327858}
      stance_ankle: {phi_a_st: -0.07552676801600268, dphi_a_st: -0.17710375992418412, bias: 0.34610783421800373}
      swing_ankle: {phi_a_sw: -0.10474355831835003, dphi_a_sw: -0.22526025661753618, bias: 0.045254379519440904}

- generation: 482
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.1201526284258638
    learning_rates: {upper_body: 0.11429217593268859, inter_leg: 0.254260117124467, stance_knee: 0.16089415665774015, swing_knee: 0.10955788764393773, stance_ankle: 0.07053839024183398, swing_ankle: 0.09684526001969648}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6084833645582353, dphi_b: 0.7232562837343213, bias: 0.6455272777659388}
      inter_leg: {phi_il: -2.0661274073426026, dphi_il: -0.034117568595531056, bias: 0.6549841768519435}
      stance_knee: {phi_k_st: -2.539274855331478, dphi_k_st: -2.8625843514246396, bias: 2.5873384942720614}
      swing_knee: {phi_k_sw: 0.06239820956644935, dphi_k_sw: -0.011617080164276584, bias: 0.04737969851482315}
      stance_ankle: {phi_a_st: -2.3300014457095415, dphi_a_st: -0.05411741886685595, bias: -1.1032396442583308}
      swing_ankle: {phi_a_sw: -0.7500193306591242, dphi_a_sw: -0.11694015264252584, bias: 0.11406389327582758}
    init:
      upper_body: {phi_b: 0.18620264382062124, dphi_b: 0.04280797972565518, bias: 0.01584520483194007}
      inter_leg: {phi_il: -0.291984104906553, dphi_il: 0.2577353752813343, bias: 0.43015920391280277}
      stance_knee: {phi_k_st: 0.005303514851637839, dphi_k_st: -0.9358629598272038, bias: -0.05877614420707143}
      swing_knee: {phi_k_sw: -0.30695655515683484, dphi_k_sw: -0.24928449590262544, bias: 0.06459980095699933}
      stance_ankle: {phi_a_st: -0.11564973622433866, dphi_a_st: -0.17601764308608933, bias: 0.328388768913242}
      swing_ankle: {phi_a_sw: -0.1360196336038349, dphi_a_sw: 0.022541183136349105, bias: -0.03587471552142432}

- generation: 483
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.2124253333557233
    learning_rates: {upper_body: 0.3375822667612173, inter_leg: 0.14831618689799517, stance_knee: 0.03751552753339844, swing_knee: 0.054873080919970466, stance_ankle: 0.11826871588385812, swing_ankle: 0.41569428870163255}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.581495079407711, dphi_b: 0.7104227850855604, bias: 0.6564558659327995}
      inter_leg: {phi_il: -2.029977593309211, dphi_il: -0.025596978769961882, bias: 0.6467447225614009}
      stance_knee: {phi_k_st: -2.49798074594768, dphi_k_st: -2.824775477906933, bias: 2.625127263142139}
      swing_knee: {phi_k_sw: 0.05430812356276554, dphi_k_sw: 0.008907608338652563, bias: 0.054627815040676785}
      stance_ankle: {phi_a_st: -2.335542248430507, dphi_a_st: -0.04669952088408277, bias: -1.1643977294699572}
      swing_ankle: {phi_a_sw: -0.6013151570039712, dphi_a_sw: -0.190768677220835, bias: 0.04731908587975171}
    init:
      upper_body: {phi_b: 0.07084451817197775, dphi_b: 0.01382092731131575, bias: 0.02487710965414578}
      inter_leg: {phi_il: -0.31867778051367707, dphi_il: 0.316746418811818, bias: 0.4419113894936117}
      stance_knee: {phi_k_st: -0.0742555676022259, dphi_k_st: -0.8956306838636083, bias: -0.026985898931476012}
      swing_knee: {phi_k_sw: -0.3134101771637551, dphi_k_sw: -0.2104271581404402, bias: 0.06933822011578268}
      stance_ankle: {phi_a_st: -0.08526410145372071, dphi_a_st: -0.20268594907893725, bias: 0.3844970720632211}
      swing_ankle: {phi_a_sw: -0.11694365829335636, dphi_a_sw: -0.2388824057528101, bias: 0.043362402110894385}

- generation: 484
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0253521140234472
    learning_rates: {upper_body: 0.1298591335465319, inter_leg: 0.1319348578410364, stance_knee: 0.24111487220186578, swing_knee: 0.06959509188356176, stance_ankle: 0.009704745440974584, swing_ankle: 0.1939435741953059}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6328135687841012, dphi_b: 0.7119199023557279, bias: 0.6633942015907054}
      inter_leg: {phi_il: -2.0799799440783233, dphi_il: -0.0195486848596734, bias: 0.6341757743569101}
      stance_knee: {phi_k_st: -2.447330095588484, dphi_k_st: -2.826627938191196, bias: 2.5649734895187577}
      swing_knee: {phi_k_sw: 0.05935932036935941, dphi_k_sw: 0.017432558723400427, bias: 0.05083973419586878}
      stance_ankle: {phi_a_st: -2.337155454091407, dphi_a_st: -0.05618897977734859, bias: -1.088179708420911}
      swing_ankle: {phi_a_sw: -0.7204011857834834, dphi_a_sw: -0.11666872400355041, bias: 0.10383394965519414}
    init:
      upper_body: {phi_b: 0.18143096315558113, dphi_b: 0.009565792970706604, bias: 0.03485685142144946}
      inter_leg: {phi_il: -0.24552928887018022, dphi_il: 0.2969471315847693, bias: 0.41826917517066914}
      stance_knee: {phi_k_st: 0.012297656628248806, dphi_k_st: -0.9582941955512299, bias: -0.06127819330542557}
      swing_knee: {phi_k_sw: -0.27532397267675146, dphi_k_sw: -0.22025273484015515, bias: 0.10711719438088488}
      stance_ankle: {phi_a_st: -0.10829320969891318, dphi_a_st: -0.1654372305116082, bias: 0.3453510392398674}
      swing_ankle: {phi_a_sw: -0.11498142599564493, dphi_a_sw: 0.0197882746368407, bias: 0.011739706137325345}

- generation: 485
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9541606654770679
    learning_rates: {upper_body: 0.03747273787256264, inter_leg: 0.07222070942909281, stance_knee: 0.2036472413586035, swing_knee: 0.09174730571215803, stance_ankle: 0.28773833192213294, swing_ankle: 0.13704993257851758}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6047145531316431, dphi_b: 0.7183264976777995, bias: 0.6681975926747504}
      inter_leg: {phi_il: -2.0721648456241564, dphi_il: -0.024949336202756616, bias: 0.6442493631403382}
      stance_knee: {phi_k_st: -2.4874770709774596, dphi_k_st: -2.821370244121673, bias: 2.563244961129159}
      swing_knee: {phi_k_sw: 0.06754527227035585, dphi_k_sw: 0.03449907370008358, bias: 0.042922282820083806}
      stance_ankle: {phi_a_st: -2.36018379202896, dphi_a_st: -0.05678007393137241, bias: -1.103883950705034}
      swing_ankle: {phi_a_sw: -0.7322125838305233, dphi_a_sw: -0.10700687466090365, bias: 0.10205675738955429}
    init:
      upper_body: {phi_b: 0.17732499391998593, dphi_b: 0.008136219936536557, bias: 0.03596807869513419}
      inter_leg: {phi_il: -0.24826327593764808, dphi_il: 0.3345550415961511, bias: 0.43465873018882945}
      stance_knee: {phi_k_st: 0.002221281157588624, dphi_k_st: -0.8892816843068482, bias: -0.06040060388776836}
      swing_knee: {phi_k_sw: -0.3252371340167922, dphi_k_sw: -0.2293942564400021, bias: 0.0766689677485661}
      stance_ankle: {phi_a_st: -0.08257788968387698, dphi_a_st: -0.17265611915143086, bias: 0.3409728491959559}
      swing_ankle: {phi_a_sw: -0.14527049429727654, dphi_a_sw: 0.030257437501288634, bias: 0.0073568717211505335}

- generation: 486
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9338916153309575
    learning_rates: {upper_body: 0.2184650897948024, inter_leg: 0.13936943227037507, stance_knee: 0.18303059570120953, swing_knee: 0.000269092255349046, stance_ankle: 0.02225919154845383, swing_ankle: 0.2269005444600818}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6311325550038729, dphi_b: 0.6985076061150484, bias: 0.6548202761446342}
      inter_leg: {phi_il: -2.0337037910778215, dphi_il: -0.01195868220347337, bias: 0.6339824940202752}
      stance_knee: {phi_k_st: -2.5150376612207324, dphi_k_st: -2.8487853216218366, bias: 2.570634224663313}
      swing_knee: {phi_k_sw: 0.05696857798223702, dphi_k_sw: 0.02745096747281478, bias: 0.04710475331473392}
      stance_ankle: {phi_a_st: -2.3358354094207447, dphi_a_st: -0.029779397163529002, bias: -1.089043458789424}
      swing_ankle: {phi_a_sw: -0.6118785937553982, dphi_a_sw: -0.11263021659031612, bias: 0.07771785061285982}
    init:
      upper_body: {phi_b: 0.20376512498357752, dphi_b: -0.045193897652260465, bias: 0.004987477465977729}
      inter_leg: {phi_il: -0.3322222112033837, dphi_il: 0.29692156473211634, bias: 0.4252179603115406}
      stance_knee: {phi_k_st: 0.006314124720176052, dphi_k_st: -0.9806267666374968, bias: -0.10095031153508172}
      swing_knee: {phi_k_sw: -0.2774612561163524, dphi_k_sw: -0.21518478272239838, bias: 0.10551985703160106}
      stance_ankle: {phi_a_st: -0.10918379199381582, dphi_a_st: -0.1768157697937421, bias: 0.3444338929580342}
      swing_ankle: {phi_a_sw: -0.12496478352335974, dphi_a_sw: 0.011632909495782367, bias: 0.06152702277999398}

- generation: 487
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9765496473137911
    learning_rates: {upper_body: 0.3444483272781055, inter_leg: 0.022046685133449588, stance_knee: 0.2933231770828209, swing_knee: 0.015856085268778637, stance_ankle: 0.06608196276948178, swing_ankle: 0.4613825666365844}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6214049986819494, dphi_b: 0.6751672183664498, bias: 0.6642053124889533}
      inter_leg: {phi_il: -2.079822746117782, dphi_il: -0.031467917133166455, bias: 0.6536005085224947}
      stance_knee: {phi_k_st: -2.508618578179462, dphi_k_st: -2.7851762680903445, bias: 2.57162044445023}
      swing_knee: {phi_k_sw: 0.05421825898836382, dphi_k_sw: 0.009105664286558353, bias: 0.053614848532889114}
      stance_ankle: {phi_a_st: -2.299206370435915, dphi_a_st: -0.028820979244063957, bias: -1.100634596494495}
      swing_ankle: {phi_a_sw: -0.6060238491652608, dphi_a_sw: -0.11929073704906981, bias: 0.08528150697372122}
    init:
      upper_body: {phi_b: 0.21346040478062436, dphi_b: 0.060831849780366834, bias: 0.02975794530305601}
      inter_leg: {phi_il: -0.24742675696859445, dphi_il: 0.314052669126721, bias: 0.4446388848786759}
      stance_knee: {phi_k_st: -0.06523564650824885, dphi_k_st: -0.9136576381757154, bias: -0.009483965937624395}
      swing_knee: {phi_k_sw: -0.29442300862062193, dphi_k_sw: -0.2132450769634583, bias: 0.0679202672807392}
      stance_ankle: {phi_a_st: -0.08862232820231478, dphi_a_st: -0.17741018686814994, bias: 0.33014474607159844}
      swing_ankle: {phi_a_sw: -0.118457249565278, dphi_a_sw: 0.020398492590254023, bias: 0.021332221300817994}

- generation: 488
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0334365160614234
    learning_rates: {upper_body: 0.03590210283131273, inter_leg: 0.19386057161814346, stance_knee: 0.24383932494834165, swing_knee: 0.07808208219384696, stance_ankle: 0.006033875372726393, swing_ankle: 0.17671780719781252}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.586466495311341, dphi_b: 0.7385073969756164, bias: 0.6637000603268428}
      inter_leg: {phi_il: -2.079061009663358, dphi_il: -0.018446186525668977, bias: 0.6582529552495541}
      stance_knee: {phi_k_st: -2.475650136239516, dphi_k_st: -2.8176594329596933, bias: 2.558145985081435}
      swing_knee: {phi_k_sw: 0.055487528880800184, dphi_k_sw: 0.02995221806727008, bias: 0.03332503121672605}
      stance_ankle: {phi_a_st: -2.299078036454915, dphi_a_st: -0.02317727740558435, bias: -1.1084602503606793}
      swing_ankle: {phi_a_sw: -0.6651992654654013, dphi_a_sw: -0.11859816397305616, bias: 0.01852721469922734}
    init:
      upper_body: {phi_b: 0.14700679109994777, dphi_b: 0.01636148701747172, bias: 0.030723740571872406}
      inter_leg: {phi_il: -0.2513866001221354, dphi_il: 0.3142233071020037, bias: 0.39039535420989463}
      stance_knee: {phi_k_st: 0.017647379135633242, dphi_k_st: -0.9350876660730916, bias: -0.08658488294050157}
      swing_knee: {phi_k_sw: -0.3052724795807998, dphi_k_sw: -0.24631683848593464, bias: 0.14082183422388558}
      stance_ankle: {phi_a_st: -0.08397229011830686, dphi_a_st: -0.19841076947992686, bias: 0.3953088525877328}
      swing_ankle: {phi_a_sw: -0.00041184226456487776, dphi_a_sw: 0.04308724189781514, bias: 0.06614715354263459}

- generation: 489
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0363316979144377
    learning_rates: {upper_body: 0.05809482475736927, inter_leg: 0.09766771280924039, stance_knee: 0.17333285564226147, swing_knee: 0.3161944186900528, stance_ankle: 0.2100558381240347, swing_ankle: 0.14860630677005623}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5885719579612292, dphi_b: 0.7107761635487504, bias: 0.6635749200597373}
      inter_leg: {phi_il: -2.084048039711066, dphi_il: -0.021358359927760737, bias: 0.6607984225838495}
      stance_knee: {phi_k_st: -2.4597354617305442, dphi_k_st: -2.8085419887836878, bias: 2.550909981635769}
      swing_knee: {phi_k_sw: 0.06520508708930649, dphi_k_sw: 0.0036257533842334842, bias: 0.05511930759711941}
      stance_ankle: {phi_a_st: -2.3350730070410264, dphi_a_st: -0.04207896871578073, bias: -1.0910573254336096}
      swing_ankle: {phi_a_sw: -0.5663893736147592, dphi_a_sw: -0.15285275150633135, bias: 0.08822638560365371}
    init:
      upper_body: {phi_b: 0.14208595264464088, dphi_b: -0.039870399924782314, bias: 0.033490307636949046}
      inter_leg: {phi_il: -0.25597739989821383, dphi_il: 0.2839069623882919, bias: 0.43227810951738666}
      stance_knee: {phi_k_st: 0.06442707638360548, dphi_k_st: -0.9121555327760825, bias: -0.05948046638234681}
      swing_knee: {phi_k_sw: -0.25892408736971545, dphi_k_sw: -0.2392256929665839, bias: 0.0651979093261249}
      stance_ankle: {phi_a_st: -0.11120531823691053, dphi_a_st: -0.14669167949479894, bias: 0.3407667172062114}
      swing_ankle: {phi_a_sw: -0.17175061858071583, dphi_a_sw: -0.15282720181112258, bias: 0.012814945315140604}

- generation: 490
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0589527967116446
    learning_rates: {upper_body: 0.07948216922160123, inter_leg: 0.092335537053409, stance_knee: 0.21662715337687605, swing_knee: 0.1238934363372109, stance_ankle: 0.20423502873085686, swing_ankle: 0.23069653325464878}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6365140524406063, dphi_b: 0.7122708849644569, bias: 0.6703024320433122}
      inter_leg: {phi_il: -2.0202028740244256, dphi_il: -0.016774519251656975, bias: 0.6339082074687388}
      stance_knee: {phi_k_st: -2.4999412572076203, dphi_k_st: -2.8582592676926173, bias: 2.5678564377451933}
      swing_knee: {phi_k_sw: 0.03552484642736005, dphi_k_sw: 0.010288703453249382, bias: 0.04060688312113349}
      stance_ankle: {phi_a_st: -2.2668845970237257, dphi_a_st: -0.02127428685758681, bias: -1.0918333994794072}
      swing_ankle: {phi_a_sw: -0.6229467184379638, dphi_a_sw: -0.1100215074716507, bias: 0.11846719017249857}
    init:
      upper_body: {phi_b: 0.21047078292995838, dphi_b: -0.05574686926530835, bias: 0.019105051334859225}
      inter_leg: {phi_il: -0.3319007664794949, dphi_il: 0.31729779957649246, bias: 0.43333192466056364}
      stance_knee: {phi_k_st: 0.008828524147917413, dphi_k_st: -0.9607887210993185, bias: -0.07773801140183217}
      swing_knee: {phi_k_sw: -0.28224888156911937, dphi_k_sw: -0.2618804302987117, bias: 0.1228437588600039}
      stance_ankle: {phi_a_st: -0.09539298098182492, dphi_a_st: -0.20049472213760025, bias: 0.3657285365080402}
      swing_ankle: {phi_a_sw: -0.11696433789993159, dphi_a_sw: 0.01104679648153047, bias: -0.02383323335838869}

- generation: 491
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0305921102537
    learning_rates: {upper_body: 0.042320781910972945, inter_leg: 0.03229413031582297, stance_knee: 0.07674075090203061, swing_knee: 0.15764165184699647, stance_ankle: 0.029320799094379346, swing_ankle: 0.5094345110495843}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5874635875216745, dphi_b: 0.6832231055877214, bias: 0.6655568683370107}
      inter_leg: {phi_il: -2.0871756247153157, dphi_il: -0.009593324300170647, bias: 0.6543458803555542}
      stance_knee: {phi_k_st: -2.4930588600683232, dphi_k_st: -2.8524570774825344, bias: 2.572225737093541}
      swing_knee: {phi_k_sw: 0.045021695709875, dphi_k_sw: 0.0369857768838549, bias: 0.04255718561435501}
      stance_ankle: {phi_a_st: -2.3480629804784767, dphi_a_st: -0.05271839678917313, bias: -1.1097586944958509}
      swing_ankle: {phi_a_sw: -0.7194417363945362, dphi_a_sw: -0.07241354402735639, bias: 0.012344493430986606}
    init:
      upper_body: {phi_b: 0.035771037940366505, dphi_b: 0.034836536592965636, bias: 0.03210111946450953}
      inter_leg: {phi_il: -0.3115175168056714, dphi_il: 0.3028428017169962, bias: 0.43138850686981495}
      stance_knee: {phi_k_st: 0.005745755437385269, dphi_k_st: -0.9714481540590935, bias: -0.007837122323214225}
      swing_knee: {phi_k_sw: -0.30014144761851735, dphi_k_sw: -0.23263166320821335, bias: 0.05892383338156184}
      stance_ankle: {phi_a_st: -0.03846478624054431, dphi_a_st: -0.18668793951309953, bias: 0.3943692848786787}
      swing_ankle: {phi_a_sw: -0.05165960028713773, dphi_a_sw: 0.012341221996848544, bias: 0.10939803135808837}

- generation: 492
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0420410051921236
    learning_rates: {upper_body: 0.042320781910972945, inter_leg: 0.03229413031582297, stance_knee: 0.1750189306829001, swing_knee: 0.15764165184699647, stance_ankle: 0.029320799094379346, swing_ankle: 0.4788292460651178}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5874635875216745, dphi_b: 0.6890944421194638, bias: 0.6691567772168076}
      inter_leg: {phi_il: -2.0871756247153157, dphi_il: -0.025169015648435558, bias: 0.6543458803555542}
      stance_knee: {phi_k_st: -2.5198261434944005, dphi_k_st: -2.8524570774825344, bias: 2.572225737093541}
      swing_knee: {phi_k_sw: 0.0583910144158659, dphi_k_sw: 0.02479182155599832, bias: 0.056474625845729896}
      stance_ankle: {phi_a_st: -2.317435945773964, dphi_a_st: -0.04087927537851717, bias: -1.1097586944958509}
      swing_ankle: {phi_a_sw: -0.6072364689343482, dphi_a_sw: -0.07241354402735639, bias: 0.11642509782856174}
    init:
      upper_body: {phi_b: 0.035771037940366505, dphi_b: -0.049478726617178295, bias: 0.003783427516128833}
      inter_leg: {phi_il: -0.3115175168056714, dphi_il: 0.30120045331435763, bias: 0.43138850686981495}
      stance_knee: {phi_k_st: 0.0025324818046982, dphi_k_st: -0.9714481540590935, bias: -0.007837122323214225}
      swing_knee: {phi_k_sw: -0.29686802670173346, dphi_k_sw: -0.22295600640906268, bias: 0.056294671600414035}
      stance_ankle: {phi_a_st: -0.0933810465360825, dphi_a_st: -0.15144467745441853, bias: 0.3943692848786787}
      swing_ankle: {phi_a_sw: -0.14356883093410347, dphi_a_sw: 0.012341221996848544, bias: -0.023184004885561445}

- generation: 493
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0449115397489477
    learning_rates: {upper_body: 0.1542413026328636, inter_leg: 0.1243020840883363, stance_knee: 0.19778629003763057, swing_knee: 0.04604028768084227, stance_ankle: 0.18232260201400347, swing_ankle: 0.5559179673707978}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5830363807031593, dphi_b: 0.7410465957899169, bias: 0.6654174465710424}
      inter_leg: {phi_il: -2.0867670034657593, dphi_il: 0.016473431318503116, bias: 0.6644508854109733}
      stance_knee: {phi_k_st: -2.427897779773451, dphi_k_st: -2.7680979135630777, bias: 2.4992207153492205}
      swing_knee: {phi_k_sw: 0.06874639022549787, dphi_k_sw: 0.009839085162562305, bias: 0.027747016318067898}
      stance_ankle: {phi_a_st: -2.3019087246622765, dphi_a_st: -0.05272485306321019, bias: -1.0810907438837898}
      swing_ankle: {phi_a_sw: -0.6226857017874505, dphi_a_sw: -0.13306120861177517, bias: 0.013207033694331374}
    init:
      upper_body: {phi_b: 0.1341328942190711, dphi_b: 0.02057468756054093, bias: 0.024754469540706862}
      inter_leg: {phi_il: -0.24954330756123336, dphi_il: 0.33213706469893045, bias: 0.41873785461901125}
      stance_knee: {phi_k_st: 0.032282061636619244, dphi_k_st: -0.9921291508774552, bias: -0.029140655937844658}
      swing_knee: {phi_k_sw: -0.3004051922245351, dphi_k_sw: -0.2005013351631123, bias: 0.11820491502456973}
      stance_ankle: {phi_a_st: -0.09678002226985732, dphi_a_st: -0.19896524960128126, bias: 0.41309342996674564}
      swing_ankle: {phi_a_sw: -0.12223556600105905, dphi_a_sw: 0.0744611015211256, bias: 0.09252416469229431}

- generation: 494
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9721503691415873
    learning_rates: {upper_body: 0.07043959908962673, inter_leg: 0.19759185398903165, stance_knee: 0.24956884924698985, swing_knee: 0.10523788446181032, stance_ankle: 0.08761232671326077, swing_ankle: 0.18167055018088976}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6298224272498, dphi_b: 0.6773144718655689, bias: 0.6696736488715118}
      inter_leg: {phi_il: -2.0770785666981646, dphi_il: -0.02058430919591166, bias: 0.6730035239233648}
      stance_knee: {phi_k_st: -2.5274422554892975, dphi_k_st: -2.825905774113327, bias: 2.5425069416131403}
      swing_knee: {phi_k_sw: 0.050344948921000325, dphi_k_sw: 0.0030297473636418095, bias: 0.027971822402555652}
      stance_ankle: {phi_a_st: -2.3065253444586657, dphi_a_st: -0.033037276422890546, bias: -1.0772374119245696}
      swing_ankle: {phi_a_sw: -0.7148591030198884, dphi_a_sw: -0.1304777731411194, bias: 0.09555658080203863}
    init:
      upper_body: {phi_b: 0.21777519888117924, dphi_b: 0.03584706834182012, bias: 0.03232958242404815}
      inter_leg: {phi_il: -0.23136790668344234, dphi_il: 0.3451105977681588, bias: 0.39641678783054984}
      stance_knee: {phi_k_st: 0.08800263344334651, dphi_k_st: -0.987271702322039, bias: 0.0063299249040278845}
      swing_knee: {phi_k_sw: -0.33519058832803894, dphi_k_sw: -0.2417016561385399, bias: 0.12609103413644507}
      stance_ankle: {phi_a_st: -0.06453032265533781, dphi_a_st: -0.19366612625129198, bias: 0.43627120011309506}
      swing_ankle: {phi_a_sw: -0.10520638419439506, dphi_a_sw: 0.030303544706763857, bias: 0.14280431089405007}

- generation: 495
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9885452495102142
    learning_rates: {upper_body: 0.01763658907917326, inter_leg: 0.13722054264863248, stance_knee: 0.13031800929999043, swing_knee: 0.11558884132126694, stance_ankle: 0.02328333927910735, swing_ankle: 0.13667869889299386}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6298732515380092, dphi_b: 0.6782935672816771, bias: 0.6703056061994376}
      inter_leg: {phi_il: -2.0761746341222858, dphi_il: -0.0239478410889789, bias: 0.6720569490842155}
      stance_knee: {phi_k_st: -2.5281201544665644, dphi_k_st: -2.827041383629841, bias: 2.537920146763756}
      swing_knee: {phi_k_sw: 0.04839018310192922, dphi_k_sw: -0.0006204511241667591, bias: 0.022197672106187158}
      stance_ankle: {phi_a_st: -2.3071497645503336, dphi_a_st: -0.03343992950176423, bias: -1.0789446769830966}
      swing_ankle: {phi_a_sw: -0.7129457334620108, dphi_a_sw: -0.12456515531859645, bias: 0.09154975473649342}
    init:
      upper_body: {phi_b: 0.2167471703178369, dphi_b: 0.034742445441877184, bias: 0.0325526498695216}
      inter_leg: {phi_il: -0.22347269152959962, dphi_il: 0.3469300211877859, bias: 0.39596061304660546}
      stance_knee: {phi_k_st: 0.08389956793878953, dphi_k_st: -0.983450555113961, bias: 0.014916209279559512}
      swing_knee: {phi_k_sw: -0.3341385129629971, dphi_k_sw: -0.23402282194442375, bias: 0.1304306971662007}
      stance_ankle: {phi_a_st: -0.06378378173822077, dphi_a_st: -0.19213499739160278, bias: 0.4364321546545608}
      swing_ankle: {phi_a_sw: -0.11395351825780171, dphi_a_sw: 0.03526053295427945, bias: 0.13177282898820672}

- generation: 496
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9532007435142767
    learning_rates: {upper_body: 0.0013698860165967143, inter_leg: 0.16573869955193382, stance_knee: 0.12764825329949428, swing_knee: 0.1408978575342792, stance_ankle: 0.17297182313235004, swing_ankle: 0.02226277824707154}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5961336655899945, dphi_b: 0.6849445684547589, bias: 0.669729143019805}
      inter_leg: {phi_il: -2.0722165690849943, dphi_il: -0.019586766593593423, bias: 0.672917263023785}
      stance_knee: {phi_k_st: -2.494289344302487, dphi_k_st: -2.8247048268802564, bias: 2.5392190884771444}
      swing_knee: {phi_k_sw: 0.05957175488918035, dphi_k_sw: -0.007439658391106335, bias: 0.028302344297682615}
      stance_ankle: {phi_a_st: -2.312697630993771, dphi_a_st: -0.040776427663402746, bias: -1.0656224995165329}
      swing_ankle: {phi_a_sw: -0.5645857270198625, dphi_a_sw: -0.13196694093754768, bias: 0.059928389228444526}
    init:
      upper_body: {phi_b: 0.05017495830073022, dphi_b: 0.056082683629777745, bias: 0.032299758324821265}
      inter_leg: {phi_il: -0.24267632983137938, dphi_il: 0.34180667973469575, bias: 0.3947213768509164}
      stance_knee: {phi_k_st: 0.05201827603391765, dphi_k_st: -0.9754887029750621, bias: -0.07376801362590231}
      swing_knee: {phi_k_sw: -0.3353954742349258, dphi_k_sw: -0.2295535452076588, bias: 0.1308906618731013}
      stance_ankle: {phi_a_st: -0.05434638173427334, dphi_a_st: -0.21348913733603261, bias: 0.4257287152296766}
      swing_ankle: {phi_a_sw: -0.08819897297835522, dphi_a_sw: 0.029555446259455585, bias: 0.03923107175789566}

- generation: 497
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9222583971046932
    learning_rates: {upper_body: 0.20863528308039037, inter_leg: 0.10895426546230531, stance_knee: 0.10832908970795627, swing_knee: 0.029267523250221063, stance_ankle: 0.1910898660510919, swing_ankle: 0.14722333908462854}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6012145696062097, dphi_b: 0.6810701809285733, bias: 0.6611159156288903}
      inter_leg: {phi_il: -2.042061619946164, dphi_il: -0.010101087244931067, bias: 0.6575716191742395}
      stance_knee: {phi_k_st: -2.4236089703931647, dphi_k_st: -2.784836261191009, bias: 2.557598552322478}
      swing_knee: {phi_k_sw: 0.05006373558069835, dphi_k_sw: 0.00904808128382575, bias: 0.022964678596596042}
      stance_ankle: {phi_a_st: -2.3058960910775443, dphi_a_st: -0.046384405056744224, bias: -1.122990977635622}
      swing_ankle: {phi_a_sw: -0.5726998902344818, dphi_a_sw: -0.1592473547734512, bias: 0.006407693395280297}
    init:
      upper_body: {phi_b: 0.05595886130285929, dphi_b: 0.05478387748536395, bias: 0.025115299987807118}
      inter_leg: {phi_il: -0.24967762947232774, dphi_il: 0.30261190720901726, bias: 0.42239173242120565}
      stance_knee: {phi_k_st: 0.03614223049541236, dphi_k_st: -0.9059159827820107, bias: -0.06353318588140067}
      swing_knee: {phi_k_sw: -0.31544694548373237, dphi_k_sw: -0.19351943747807576, bias: 0.08399938992594154}
      stance_ankle: {phi_a_st: -0.07927136195495325, dphi_a_st: -0.19937925679868734, bias: 0.4001632386280736}
      swing_ankle: {phi_a_sw: -0.08468721095191498, dphi_a_sw: -0.16351275351722303, bias: 0.08854456482575869}

- generation: 498
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8882357585206656
    learning_rates: {upper_body: 0.01909275944800035, inter_leg: 0.2361993419813459, stance_knee: 0.10672887390132903, swing_knee: 0.15978754415712926, stance_ankle: 0.23753368536750802, swing_ankle: 0.10666736579057892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5929790139290898, dphi_b: 0.7213753248480265, bias: 0.6692883313466339}
      inter_leg: {phi_il: -2.0803716608757625, dphi_il: -0.022789379282923773, bias: 0.6766797255279502}
      stance_knee: {phi_k_st: -2.494900021678887, dphi_k_st: -2.81818125337629, bias: 2.544330128730689}
      swing_knee: {phi_k_sw: 0.06046221407757579, dphi_k_sw: 0.010607358379510353, bias: 0.03708003125191365}
      stance_ankle: {phi_a_st: -2.309160660849413, dphi_a_st: -0.0482973281094257, bias: -1.1352654123350239}
      swing_ankle: {phi_a_sw: -0.6768509541838622, dphi_a_sw: -0.15534972607453917, bias: 0.07232595362980551}
    init:
      upper_body: {phi_b: 0.048162939663609086, dphi_b: -0.008984742939934908, bias: 0.030431306939690445}
      inter_leg: {phi_il: -0.24008106587761194, dphi_il: 0.3431904212443232, bias: 0.3858778962758838}
      stance_knee: {phi_k_st: 0.05156240184222849, dphi_k_st: -0.9694178993303869, bias: -0.10616097364469411}
      swing_knee: {phi_k_sw: -0.3124874757540947, dphi_k_sw: -0.23876868843254562, bias: 0.13606104533094868}
      stance_ankle: {phi_a_st: -0.06043501289087762, dphi_a_st: -0.2216539327206947, bias: 0.42428525979425114}
      swing_ankle: {phi_a_sw: 0.015937073794029633, dphi_a_sw: -0.19089217242785017, bias: 0.02918767126415327}

- generation: 499
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9942813228291507
    learning_rates: {upper_body: 0.05297202025320141, inter_leg: 0.2799009807849664, stance_knee: 0.06462222847752583, swing_knee: 0.2552171807186827, stance_ankle: 0.0014666038207787717, swing_ankle: 0.1610375952489554}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6467838216423845, dphi_b: 0.7058107312340532, bias: 0.6690584049842967}
      inter_leg: {phi_il: -2.0722798816553745, dphi_il: -0.0026567964529264146, bias: 0.6487154312143697}
      stance_knee: {phi_k_st: -2.5226045151606713, dphi_k_st: -2.7988800808308243, bias: 2.5444117741503494}
      swing_knee: {phi_k_sw: 0.03161536064811974, dphi_k_sw: 0.018142640017603566, bias: 0.029374589977724148}
      stance_ankle: {phi_a_st: -2.305428131759807, dphi_a_st: -0.03958573100650521, bias: -1.0885768578181862}
      swing_ankle: {phi_a_sw: -0.6015916461052366, dphi_a_sw: -0.14791111640096205, bias: 0.05706871873906281}
    init:
      upper_body: {phi_b: 0.18161418266030765, dphi_b: 0.036450418658836005, bias: 0.028395799521733236}
      inter_leg: {phi_il: -0.2717874679264321, dphi_il: 0.29414164800244463, bias: 0.4042949928801988}
      stance_knee: {phi_k_st: 0.05831056215056495, dphi_k_st: -0.9267696781966606, bias: 0.01358754125936165}
      swing_knee: {phi_k_sw: -0.3616194115671833, dphi_k_sw: -0.2413746299206061, bias: 0.13581718667664403}
      stance_ankle: {phi_a_st: -0.06336439895913526, dphi_a_st: -0.18678211151132723, bias: 0.3254480855306954}
      swing_ankle: {phi_a_sw: -0.07609624728449237, dphi_a_sw: -0.17820938153858798, bias: 0.04391232340734466}

- generation: 500
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0547390657616142
    learning_rates: {upper_body: 0.19948187838130496, inter_leg: 0.043936833617640385, stance_knee: 0.274911323753094, swing_knee: 0.09694776633933544, stance_ankle: 0.18932282207864923, swing_ankle: 0.5141008038031372}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.620646117658308, dphi_b: 0.6849300377253871, bias: 0.6369861221180924}
      inter_leg: {phi_il: -2.093779078325942, dphi_il: -0.03426886500699473, bias: 0.6805415433375214}
      stance_knee: {phi_k_st: -2.4996131507901342, dphi_k_st: -2.832389841529687, bias: 2.5480272930611565}
      swing_knee: {phi_k_sw: 0.047913050080207374, dphi_k_sw: 0.002439078930238136, bias: 0.0249212347318667}
      stance_ankle: {phi_a_st: -2.300259074751743, dphi_a_st: -0.026742048715393034, bias: -1.0955177641464593}
      swing_ankle: {phi_a_sw: -0.7069513809990238, dphi_a_sw: -0.17864495126859006, bias: -0.011140566749079707}
    init:
      upper_body: {phi_b: 0.20605489115507872, dphi_b: 0.07178348545194789, bias: 0.06448121678147183}
      inter_leg: {phi_il: -0.26207406725391996, dphi_il: 0.2956665629816039, bias: 0.3947278910331539}
      stance_knee: {phi_k_st: 0.042588529960253085, dphi_k_st: -0.9709533251829625, bias: -0.12290909412229319}
      swing_knee: {phi_k_sw: -0.3026269696647992, dphi_k_sw: -0.2379070656980307, bias: 0.12110969221345329}
      stance_ankle: {phi_a_st: -0.11497439012970254, dphi_a_st: -0.17975791312575815, bias: 0.39654137965200964}
      swing_ankle: {phi_a_sw: 0.08332794600748497, dphi_a_sw: -0.1470013754133174, bias: 0.06253362504380916}

- generation: 501
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.09274686604583
    learning_rates: {upper_body: 0.1798836353170514, inter_leg: 0.3760660373286624, stance_knee: 0.12965949408853622, swing_knee: 0.24446150861814422, stance_ankle: 0.1256806296544275, swing_ankle: 0.11428031273562986}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5995969851212222, dphi_b: 0.6911398669613151, bias: 0.671269159828578}
      inter_leg: {phi_il: -2.101713998291142, dphi_il: -0.03148855443170566, bias: 0.665168818626853}
      stance_knee: {phi_k_st: -2.443403680728229, dphi_k_st: -2.7980655747686276, bias: 2.5459719955896056}
      swing_knee: {phi_k_sw: 0.05152971754283757, dphi_k_sw: -0.0032360039471085594, bias: 0.04731898823470646}
      stance_ankle: {phi_a_st: -2.3337072104275878, dphi_a_st: -0.04724653304076725, bias: -1.0913338493439357}
      swing_ankle: {phi_a_sw: -0.5566657020613742, dphi_a_sw: -0.15631544439264258, bias: 0.1000618221977806}
    init:
      upper_body: {phi_b: 0.19884100273733332, dphi_b: 0.029183128916238185, bias: 0.026597586449703003}
      inter_leg: {phi_il: -0.2435240272210071, dphi_il: 0.32599262433980214, bias: 0.3884966535459288}
      stance_knee: {phi_k_st: -0.005570478044333767, dphi_k_st: -0.8898047476137234, bias: -0.11373906604863766}
      swing_knee: {phi_k_sw: -0.33243587348951037, dphi_k_sw: -0.20524908373320214, bias: 0.04982102596218316}
      stance_ankle: {phi_a_st: -0.07321918807519325, dphi_a_st: -0.21712759093086578, bias: 0.34808632076383705}
      swing_ankle: {phi_a_sw: -0.13027244412678252, dphi_a_sw: -0.1819774908613965, bias: 0.14640220775158444}

- generation: 502
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0547390657616142
    learning_rates: {upper_body: 0.088221640227219, inter_leg: 0.08670961871702745, stance_knee: 0.022925666152106908, swing_knee: 0.07830926724456189, stance_ankle: 0.12003782335847327, swing_ankle: 0.11881901952147281}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5878433980001196, dphi_b: 0.7090970700290626, bias: 0.6602711274578109}
      inter_leg: {phi_il: -2.038894938659264, dphi_il: 0.020267624836256746, bias: 0.6372040233853727}
      stance_knee: {phi_k_st: -2.4996131507901342, dphi_k_st: -2.7996968425153375, bias: 2.569495485110031}
      swing_knee: {phi_k_sw: 0.05732440889602794, dphi_k_sw: 0.0033081885030412502, bias: 0.035590856619482275}
      stance_ankle: {phi_a_st: -2.3084475371333695, dphi_a_st: -0.03689538406447806, bias: -1.1555530600508503}
      swing_ankle: {phi_a_sw: -0.6568449534174464, dphi_a_sw: -0.17587330402445758, bias: -0.011140566749079707}
    init:
      upper_body: {phi_b: 0.04326881192687507, dphi_b: 0.0559549430217933, bias: 0.026864082600831413}
      inter_leg: {phi_il: -0.2540620166927967, dphi_il: 0.2835195156217978, bias: 0.4270551932031825}
      stance_knee: {phi_k_st: 0.042588529960253085, dphi_k_st: -0.9644338057293981, bias: -0.12024369921966087}
      swing_knee: {phi_k_sw: -0.3225646126416021, dphi_k_sw: -0.17669682857212454, bias: 0.09710112547095479}
      stance_ankle: {phi_a_st: -0.07981856573825538, dphi_a_st: -0.18953266685396059, bias: 0.4151915348546996}
      swing_ankle: {phi_a_sw: -0.032976547564981806, dphi_a_sw: -0.012929931865583468, bias: 0.06253362504380916}

- generation: 503
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.088783172423586
    learning_rates: {upper_body: 0.11904989322495171, inter_leg: 0.06948387353168117, stance_knee: 0.47890257377386897, swing_knee: 0.06784482581883454, stance_ankle: 0.03684158050571466, swing_ankle: 0.14458090139072508}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.608696431081661, dphi_b: 0.7050118242015307, bias: 0.6606472365838395}
      inter_leg: {phi_il: -2.1028909567843996, dphi_il: -0.01886825253227026, bias: 0.6581950136853311}
      stance_knee: {phi_k_st: -2.494779940715626, dphi_k_st: -2.915495784667874, bias: 2.5260325921369184}
      swing_knee: {phi_k_sw: 0.03575864440444904, dphi_k_sw: 0.0014410332784154357, bias: 0.03777508077063475}
      stance_ankle: {phi_a_st: -2.3506977827839504, dphi_a_st: -0.024559549221691263, bias: -1.103892323585108}
      swing_ankle: {phi_a_sw: -0.6325181355103856, dphi_a_sw: -0.11296665378638261, bias: 0.0716572017630584}
    init:
      upper_body: {phi_b: 0.20780067444491943, dphi_b: 0.028621911502915598, bias: 0.041771312533946794}
      inter_leg: {phi_il: -0.2643741407031325, dphi_il: 0.3533453325120062, bias: 0.401288779374042}
      stance_knee: {phi_k_st: 0.024974400447585282, dphi_k_st: -1.0938469400244601, bias: -0.07798712795429939}
      swing_knee: {phi_k_sw: -0.31348983410760617, dphi_k_sw: -0.20219209884181727, bias: 0.13105723906742817}
      stance_ankle: {phi_a_st: -0.0891887518012181, dphi_a_st: -0.19098990430676985, bias: 0.3009820488805738}
      swing_ankle: {phi_a_sw: 0.008473042263485202, dphi_a_sw: -0.23541335213166192, bias: 0.03632836892976433}

- generation: 504
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0065307471291727
    learning_rates: {upper_body: 0.21947214583108832, inter_leg: 0.08556755445927003, stance_knee: 0.32324365776549596, swing_knee: 0.24438724834354203, stance_ankle: 0.06873339823076718, swing_ankle: 0.5318910265532801}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.587895889918079, dphi_b: 0.6836240803806047, bias: 0.6958166053349866}
      inter_leg: {phi_il: -2.1177726013584595, dphi_il: 0.017296234060351228, bias: 0.6805154657822512}
      stance_knee: {phi_k_st: -2.4464656028233644, dphi_k_st: -2.8196689125717773, bias: 2.5502440846234977}
      swing_knee: {phi_k_sw: 0.05752449484480774, dphi_k_sw: 0.0036793806361961673, bias: 0.03181140253455282}
      stance_ankle: {phi_a_st: -2.34408708635569, dphi_a_st: -0.02626888523645819, bias: -1.0955088946382627}
      swing_ankle: {phi_a_sw: -0.7068110731568379, dphi_a_sw: -0.17954827742173998, bias: 0.04683052102957273}
    init:
      upper_body: {phi_b: 0.052278037477581175, dphi_b: 0.07220769159752641, bias: 0.026765179767017522}
      inter_leg: {phi_il: -0.25506074853660704, dphi_il: 0.35079133612554303, bias: 0.3945407417845346}
      stance_knee: {phi_k_st: 0.01564151218200137, dphi_k_st: -0.8879062216255114, bias: -0.12371294551218369}
      swing_knee: {phi_k_sw: -0.35054554844756886, dphi_k_sw: -0.23672286066431683, bias: 0.14280864160130333}
      stance_ankle: {phi_a_st: -0.08273057832102597, dphi_a_st: -0.1810147309739567, bias: 0.3965486092146455}
      swing_ankle: {phi_a_sw: 0.08243256896399338, dphi_a_sw: -0.14764977993710504, bias: 0.10617375743436613}

- generation: 505
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9736928807516299
    learning_rates: {upper_body: 0.029090748681687466, inter_leg: 0.2225709586487573, stance_knee: 0.299695882383748, swing_knee: 0.023453847504535483, stance_ankle: 0.03820083291929091, swing_ankle: 0.4197676992748604}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6129730742644013, dphi_b: 0.7201223519739125, bias: 0.665664820018723}
      inter_leg: {phi_il: -2.0877555370307697, dphi_il: -0.035026290751352676, bias: 0.6691275370657174}
      stance_knee: {phi_k_st: -2.4520283321438505, dphi_k_st: -2.755974260060636, bias: 2.573154458251919}
      swing_knee: {phi_k_sw: 0.051497379698605524, dphi_k_sw: -0.0024461914651493187, bias: 0.02577502922909497}
      stance_ankle: {phi_a_st: -2.313471644933546, dphi_a_st: -0.03938751365244553, bias: -1.1478880016532695}
      swing_ankle: {phi_a_sw: -0.5271334807873448, dphi_a_sw: -0.2440052593837241, bias: 0.0407724198941955}
    init:
      upper_body: {phi_b: 0.05182078908944572, dphi_b: 0.021770458845983984, bias: 0.027668114659687958}
      inter_leg: {phi_il: -0.2379494587940737, dphi_il: 0.3197067715929968, bias: 0.3945776763373014}
      stance_knee: {phi_k_st: -0.0017285015084769083, dphi_k_st: -0.8590212704471523, bias: -0.055495493417914446}
      swing_knee: {phi_k_sw: -0.31002641847835993, dphi_k_sw: -0.22997786207688067, bias: 0.118244054449315}
      stance_ankle: {phi_a_st: -0.11957517331178064, dphi_a_st: -0.1902452403611292, bias: 0.43162024989107073}
      swing_ankle: {phi_a_sw: -0.12828824383480106, dphi_a_sw: -0.20814549218751036, bias: 0.04464316881396095}

- generation: 506
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9574302009752649
    learning_rates: {upper_body: 0.07797811626864655, inter_leg: 0.006452295938874626, stance_knee: 0.10424311128426066, swing_knee: 0.25512348900372583, stance_ankle: 0.3219561447984616, swing_ankle: 0.4038253004599748}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6102163489337256, dphi_b: 0.7160479276838936, bias: 0.6437388198802364}
      inter_leg: {phi_il: -2.0304598147582693, dphi_il: -0.007391486155979335, bias: 0.6794324998820866}
      stance_knee: {phi_k_st: -2.4743109987503913, dphi_k_st: -2.8371039630753643, bias: 2.5490141828962116}
      swing_knee: {phi_k_sw: 0.06550770432805059, dphi_k_sw: -0.006102109031673555, bias: 0.022840298951082978}
      stance_ankle: {phi_a_st: -2.3454869935780907, dphi_a_st: -0.06060827221589201, bias: -1.0701704388959588}
      swing_ankle: {phi_a_sw: -0.5173162864042522, dphi_a_sw: -0.11254704476325327, bias: 0.024629290937160025}
    init:
      upper_body: {phi_b: 0.05370527404134737, dphi_b: 0.06578196392360061, bias: 0.030153316950880377}
      inter_leg: {phi_il: -0.24898760942013104, dphi_il: 0.3596575060605567, bias: 0.39837134357208165}
      stance_knee: {phi_k_st: 0.10176331449770425, dphi_k_st: -0.9904403965655518, bias: -0.10284894879022163}
      swing_knee: {phi_k_sw: -0.32963743618012464, dphi_k_sw: -0.2123161188339773, bias: 0.11407589186177}
      stance_ankle: {phi_a_st: -0.04854766233581681, dphi_a_st: -0.1935926417498332, bias: 0.38101510792974114}
      swing_ankle: {phi_a_sw: -0.08313357321591022, dphi_a_sw: -0.09620450390762877, bias: 0.03624606891332546}

- generation: 507
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.033974494839252
    learning_rates: {upper_body: 0.021439344602911845, inter_leg: 0.25391449798097343, stance_knee: 0.13503907166977916, swing_knee: 0.015888343198698255, stance_ankle: 0.20396942328993511, swing_ankle: 0.20830380560289197}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6060194621706616, dphi_b: 0.7001622023938091, bias: 0.6773441185052249}
      inter_leg: {phi_il: -1.955660628928375, dphi_il: -0.038381284103053484, bias: 0.6409132235206467}
      stance_knee: {phi_k_st: -2.5112339103135093, dphi_k_st: -2.789241028050595, bias: 2.5441719690804114}
      swing_knee: {phi_k_sw: 0.064219967789973, dphi_k_sw: -0.001652619996555768, bias: 0.03638274801762955}
      stance_ankle: {phi_a_st: -2.3806846573725595, dphi_a_st: -0.04262693556185286, bias: -1.1003523662863817}
      swing_ankle: {phi_a_sw: -0.6525298780596361, dphi_a_sw: -0.16404463422674448, bias: 0.02761560749784705}
    init:
      upper_body: {phi_b: 0.19662580907955615, dphi_b: 0.0635239777683422, bias: 0.02230856294489094}
      inter_leg: {phi_il: -0.26829679649445787, dphi_il: 0.28988474206628934, bias: 0.4477809141350405}
      stance_knee: {phi_k_st: 0.0146447032238105, dphi_k_st: -0.8796363578584326, bias: -0.12486575467285069}
      swing_knee: {phi_k_sw: -0.3481179288874061, dphi_k_sw: -0.19836959483338898, bias: 0.06659221411321464}
      stance_ankle: {phi_a_st: -0.09306369383677737, dphi_a_st: -0.2289057059652598, bias: 0.42584859097616173}
      swing_ankle: {phi_a_sw: -0.03172715251379549, dphi_a_sw: -0.18357692183464083, bias: 0.003301311808665616}

- generation: 508
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9950910175786545
    learning_rates: {upper_body: 0.06364251321452297, inter_leg: 0.13103570155399635, stance_knee: 0.2787014136184744, swing_knee: 0.0528381973361565, stance_ankle: 0.02516104240066345, swing_ankle: 0.5007042391112512}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5918563437869577, dphi_b: 0.7117927699094805, bias: 0.6805163717890855}
      inter_leg: {phi_il: -2.1108044672549737, dphi_il: 0.018560745896691433, bias: 0.656960797434329}
      stance_knee: {phi_k_st: -2.4996646834177314, dphi_k_st: -2.819807936422956, bias: 2.5660906988489662}
      swing_knee: {phi_k_sw: 0.05248546010968598, dphi_k_sw: 0.0007328796793757129, bias: 0.027296644549085636}
      stance_ankle: {phi_a_st: -2.283856841347392, dphi_a_st: -0.041541565478318845, bias: -1.127603944606238}
      swing_ankle: {phi_a_sw: -0.719972338552485, dphi_a_sw: -0.1998857121082649, bias: 0.0321306102587298}
    init:
      upper_body: {phi_b: 0.12683495509297335, dphi_b: 0.025180774488153337, bias: 0.011354972124164748}
      inter_leg: {phi_il: -0.25455907205236245, dphi_il: 0.3442690863149907, bias: 0.38789766840592127}
      stance_knee: {phi_k_st: -0.011763587843132885, dphi_k_st: -0.9795796680836129, bias: -0.0388172924449173}
      swing_knee: {phi_k_sw: -0.37227429170920007, dphi_k_sw: -0.2262540646336556, bias: 0.11639324106484619}
      stance_ankle: {phi_a_st: -0.0703677316947368, dphi_a_st: -0.19125510315417524, bias: 0.3438511845657015}
      swing_ankle: {phi_a_sw: -0.022080893126677652, dphi_a_sw: -0.09830263875068329, bias: 0.027130357597155357}

- generation: 509
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.965967946058051
    learning_rates: {upper_body: 0.1350742387073722, inter_leg: 0.34262163199357976, stance_knee: 0.6222408017178042, swing_knee: 0.14701175039840111, stance_ankle: 0.09420816979098759, swing_ankle: 0.4281294934270946}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5966716601641433, dphi_b: 0.7161395962270835, bias: 0.6933315404114285}
      inter_leg: {phi_il: -2.1125947914259657, dphi_il: 0.02289346633826282, bias: 0.6648508197904762}
      stance_knee: {phi_k_st: -2.457068103068076, dphi_k_st: -2.863270710482897, bias: 2.563476999039908}
      swing_knee: {phi_k_sw: 0.06152403929540258, dphi_k_sw: 0.023359594434301117, bias: 0.016194682067696087}
      stance_ankle: {phi_a_st: -2.328247652006826, dphi_a_st: -0.05182349322855062, bias: -1.1118430572011462}
      swing_ankle: {phi_a_sw: -0.6397656164626404, dphi_a_sw: -0.20551686976681133, bias: 0.0632953163454235}
    init:
      upper_body: {phi_b: 0.05299496349838569, dphi_b: 0.021154219280665666, bias: 0.01653911787208085}
      inter_leg: {phi_il: -0.2658601683025036, dphi_il: 0.3296658630999445, bias: 0.3745876726489485}
      stance_knee: {phi_k_st: -0.004641987427136325, dphi_k_st: -1.069882617576619, bias: -0.0028266279467283467}
      swing_knee: {phi_k_sw: -0.3077714947792481, dphi_k_sw: -0.1904810814596789, bias: 0.13286997740426995}
      stance_ankle: {phi_a_st: -0.08002766543804717, dphi_a_st: -0.1891193727901346, bias: 0.3963134962325172}
      swing_ankle: {phi_a_sw: -0.08166743281234692, dphi_a_sw: -0.14776419874159558, bias: 0.03105244436556394}

- generation: 510
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8642882642803987
    learning_rates: {upper_body: 0.08558469751751933, inter_leg: 0.05977195094035631, stance_knee: 0.2209468839887722, swing_knee: 0.051370107701536674, stance_ankle: 0.16932478277280344, swing_ankle: 0.008704832952814892}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6139791856916685, dphi_b: 0.7169199181341323, bias: 0.6685754221091437}
      inter_leg: {phi_il: -2.03611706398723, dphi_il: -0.01789952275212592, bias: 0.6590672109059891}
      stance_knee: {phi_k_st: -2.495202769781045, dphi_k_st: -2.8337668889101413, bias: 2.549062910831106}
      swing_knee: {phi_k_sw: 0.05210453227811123, dphi_k_sw: 0.005511214038550693, bias: 0.02900594708174936}
      stance_ankle: {phi_a_st: -2.324146229850852, dphi_a_st: -0.04538990077925785, bias: -1.108158604900113}
      swing_ankle: {phi_a_sw: -0.6150334415758603, dphi_a_sw: -0.11127911525338405, bias: 0.037060672752290656}
    init:
      upper_body: {phi_b: 0.21472416710908684, dphi_b: 0.062409011829070826, bias: 0.025717773263034677}
      inter_leg: {phi_il: -0.2558617273215712, dphi_il: 0.3132892255121984, bias: 0.40327499110103004}
      stance_knee: {phi_k_st: 0.019881768671902576, dphi_k_st: -0.9694461327378581, bias: -0.10322244872087076}
      swing_knee: {phi_k_sw: -0.30115518357987564, dphi_k_sw: -0.22650105823770936, bias: 0.11355176152612907}
      stance_ankle: {phi_a_st: -0.10898481054177009, dphi_a_st: -0.22561546115710057, bias: 0.43933776072507724}
      swing_ankle: {phi_a_sw: -0.14522555158706316, dphi_a_sw: -0.10271907542178482, bias: 0.0583363592842194}

- generation: 511
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9363469384463035
    learning_rates: {upper_body: 0.11575982229599743, inter_leg: 0.2963784556103952, stance_knee: 0.3342519286451592, swing_knee: 0.009132322212376892, stance_ankle: 0.10338675814618374, swing_ankle: 0.03328864720203504}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6259016483134376, dphi_b: 0.7476814542761709, bias: 0.6663793481557163}
      inter_leg: {phi_il: -2.095258176392862, dphi_il: -0.06137934132960332, bias: 0.6681128311889785}
      stance_knee: {phi_k_st: -2.475607858953189, dphi_k_st: -2.8275284785029093, bias: 2.530573537441627}
      swing_knee: {phi_k_sw: 0.04864750554167394, dphi_k_sw: 0.010570667983511844, bias: 0.028757374208479167}
      stance_ankle: {phi_a_st: -2.3409056945378426, dphi_a_st: -0.0509196968612369, bias: -1.100053335322017}
      swing_ankle: {phi_a_sw: -0.6427510866701911, dphi_a_sw: -0.20315644130997346, bias: 0.03423142480920499}
    init:
      upper_body: {phi_b: 0.21152629235878725, dphi_b: -0.032051972381884106, bias: 0.026815951618423754}
      inter_leg: {phi_il: -0.3047212449999356, dphi_il: 0.30202604439687586, bias: 0.354916991021886}
      stance_knee: {phi_k_st: 0.07868926634905882, dphi_k_st: -0.9824599881252934, bias: -0.08928984813699012}
      swing_knee: {phi_k_sw: -0.3063893276358115, dphi_k_sw: -0.177875985722117, bias: 0.1410442623288552}
      stance_ankle: {phi_a_st: -0.07545590922675814, dphi_a_st: -0.24137452177594132, bias: 0.4289974773205064}
      swing_ankle: {phi_a_sw: -0.0357962606371892, dphi_a_sw: -0.18045843659831437, bias: 0.05462105873960657}

- generation: 512
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9873241626196355
    learning_rates: {upper_body: 0.03504449867414695, inter_leg: 0.2025727346770423, stance_knee: 0.03469904110660409, swing_knee: 0.08314769679737476, stance_ankle: 0.24089849505785335, swing_ankle: 0.0342585818904622}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.594042960899988, dphi_b: 0.695370145732647, bias: 0.6729427858770829}
      inter_leg: {phi_il: -2.1283281460426364, dphi_il: 0.004713523331882589, bias: 0.6747735861319849}
      stance_knee: {phi_k_st: -2.430718523750247, dphi_k_st: -2.7875319583725244, bias: 2.515612848259449}
      swing_knee: {phi_k_sw: 0.05340649545822654, dphi_k_sw: -0.008336978505830232, bias: 0.030179715327844175}
      stance_ankle: {phi_a_st: -2.389197332134215, dphi_a_st: -0.054810115592102124, bias: -1.075857595383247}
      swing_ankle: {phi_a_sw: -0.6428989816046632, dphi_a_sw: -0.2038010620232344, bias: 0.09217995955680398}
    init:
      upper_body: {phi_b: 0.06142097473596511, dphi_b: 0.021543097725887903, bias: 0.030840110965090674}
      inter_leg: {phi_il: -0.2486939017171944, dphi_il: 0.3143914476366109, bias: 0.3694847355295608}
      stance_knee: {phi_k_st: 0.029096188859028385, dphi_k_st: -0.8806236521103831, bias: -0.14468417720378213}
      swing_knee: {phi_k_sw: -0.31196395000156285, dphi_k_sw: -0.20952866883212035, bias: 0.1273003443040071}
      stance_ankle: {phi_a_st: -0.10673066582917655, dphi_a_st: -0.231768756551207, bias: 0.3993505480182224}
      swing_ankle: {phi_a_sw: -0.037290094560168886, dphi_a_sw: -0.17635972918610957, bias: 0.12879796695854123}

- generation: 513
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.211968049955396
    learning_rates: {upper_body: 0.014470729702704573, inter_leg: 0.21220535726064144, stance_knee: 0.067758088825541, swing_knee: 0.04783549268203349, stance_ankle: 0.17032664942018977, swing_ankle: 0.21994489513445212}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6082838341954593, dphi_b: 0.7159562197913327, bias: 0.6797769655271136}
      inter_leg: {phi_il: -2.040822458243296, dphi_il: -0.03493618359346424, bias: 0.6681018869580764}
      stance_knee: {phi_k_st: -2.4344363500710955, dphi_k_st: -2.798973328648897, bias: 2.597409634975653}
      swing_knee: {phi_k_sw: 0.04192643113416373, dphi_k_sw: -0.0012000235231584256, bias: 0.02221100057832645}
      stance_ankle: {phi_a_st: -2.3128876300599783, dphi_a_st: -0.047248496197444326, bias: -1.0756648077009452}
      swing_ankle: {phi_a_sw: -0.6571888776731967, dphi_a_sw: -0.1630225974497095, bias: 0.053759994442385654}
    init:
      upper_body: {phi_b: 0.02831507856756874, dphi_b: 0.06315051345817373, bias: 0.009218720328378716}
      inter_leg: {phi_il: -0.2279252842993818, dphi_il: 0.3196921303004519, bias: 0.3532047201408474}
      stance_knee: {phi_k_st: 0.03533013587565752, dphi_k_st: -0.8644524152653549, bias: -0.06078874051684284}
      swing_knee: {phi_k_sw: -0.3640014367908795, dphi_k_sw: -0.1766655761995583, bias: 0.14316290664947565}
      stance_ankle: {phi_a_st: -0.1283493144954089, dphi_a_st: -0.251011576976037, bias: 0.4084341401272014}
      swing_ankle: {phi_a_sw: -0.04649925699581978, dphi_a_sw: -0.10375700919346892, bias: 0.07038388395027441}

- generation: 514
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0051293961831398
    learning_rates: {upper_body: 0.17392062599724153, inter_leg: 0.33006453524655055, stance_knee: 0.04900558335355783, swing_knee: 0.07715300015040964, stance_ankle: 0.014236219920331653, swing_ankle: 0.10871844095409257}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.628871548912154, dphi_b: 0.6475763987689359, bias: 0.6962831425407118}
      inter_leg: {phi_il: -2.1224776186722925, dphi_il: -0.0412996739504364, bias: 0.6758284604421089}
      stance_knee: {phi_k_st: -2.4331196088584095, dphi_k_st: -2.7918913582045786, bias: 2.520101403059704}
      swing_knee: {phi_k_sw: 0.04302791544111458, dphi_k_sw: -0.00017225987531995033, bias: 0.03067667804026394}
      stance_ankle: {phi_a_st: -2.3439621382241507, dphi_a_st: -0.05367823158690403, bias: -1.1173843043600145}
      swing_ankle: {phi_a_sw: -0.5100678684692944, dphi_a_sw: -0.15390560070648873, bias: 0.04209184395260287}
    init:
      upper_body: {phi_b: 0.21482811822449824, dphi_b: 0.10606718188487725, bias: 0.023511211155171872}
      inter_leg: {phi_il: -0.2246373842728025, dphi_il: 0.25744913662827446, bias: 0.3833402207495138}
      stance_knee: {phi_k_st: 0.028910037304483802, dphi_k_st: -0.8809505191788033, bias: -0.10699006972839938}
      swing_knee: {phi_k_sw: -0.307717834457201, dphi_k_sw: -0.1767650784323239, bias: 0.13939538834407186}
      stance_ankle: {phi_a_st: -0.0884137068095758, dphi_a_st: -0.23525623184729927, bias: 0.3979131651348989}
      swing_ankle: {phi_a_sw: -0.2160008631470576, dphi_a_sw: -0.1195210349256299, bias: 0.04736629834182282}

- generation: 515
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0237445976911705
    learning_rates: {upper_body: 0.17594707079203165, inter_leg: 0.020712526067641936, stance_knee: 0.3146322047164774, swing_knee: 0.013045247393572545, stance_ankle: 0.17368770932717792, swing_ankle: 0.3375458417742223}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.64023912493835, dphi_b: 0.7182267360738505, bias: 0.6838191583742019}
      inter_leg: {phi_il: -2.0399403302197308, dphi_il: 0.002178570017690235, bias: 0.6424485560078017}
      stance_knee: {phi_k_st: -2.512927235604744, dphi_k_st: -2.82582335763794, bias: 2.5129204519786845}
      swing_knee: {phi_k_sw: 0.04846276182911401, dphi_k_sw: -0.0019176901041605804, bias: 0.030373999494020868}
      stance_ankle: {phi_a_st: -2.339092533161364, dphi_a_st: -0.02601101740613633, bias: -1.084331911057858}
      swing_ankle: {phi_a_sw: -0.511977454371128, dphi_a_sw: -0.07525122338706153, bias: 0.05543149982446611}
    init:
      upper_body: {phi_b: 0.2262184599582626, dphi_b: 0.0660312899097648, bias: 0.03174496328160701}
      inter_leg: {phi_il: -0.24367523367795277, dphi_il: 0.38153744103658815, bias: 0.3701540767677437}
      stance_knee: {phi_k_st: 0.04627614118565894, dphi_k_st: -0.894951471700111, bias: -0.11965676752628554}
      swing_knee: {phi_k_sw: -0.30821760003992127, dphi_k_sw: -0.17259130059733507, bias: 0.1273963277564679}
      stance_ankle: {phi_a_st: -0.07379505006736885, dphi_a_st: -0.24411812072549735, bias: 0.421021832196566}
      swing_ankle: {phi_a_sw: -0.24465336458517284, dphi_a_sw: -0.14407767690018525, bias: 0.11321531580289357}

- generation: 516
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0656485649117113
    learning_rates: {upper_body: 0.16699436896328307, inter_leg: 0.267779647790629, stance_knee: 0.029434514470518626, swing_knee: 0.09044297291627203, stance_ankle: 0.03623644538484774, swing_ankle: 0.06691753443174987}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6088051331968154, dphi_b: 0.6828217699735466, bias: 0.680067136254168}
      inter_leg: {phi_il: -2.0804140938959375, dphi_il: 0.012693275529868472, bias: 0.6725802693738211}
      stance_knee: {phi_k_st: -2.474225509332083, dphi_k_st: -2.838245438499074, bias: 2.5601276969824203}
      swing_knee: {phi_k_sw: 0.041146917556612275, dphi_k_sw: -0.003553768948037372, bias: 0.03520736722987311}
      stance_ankle: {phi_a_st: -2.2963159895135896, dphi_a_st: -0.056552193947462574, bias: -1.0677004584547591}
      swing_ankle: {phi_a_sw: -0.6436293409658899, dphi_a_sw: -0.16205581552005913, bias: 0.03623926662402399}
    init:
      upper_body: {phi_b: 0.06393053451212555, dphi_b: 0.08024116285162233, bias: 0.023879863207411534}
      inter_leg: {phi_il: -0.2443063167539934, dphi_il: 0.3197464737790004, bias: 0.37439225489805883}
      stance_knee: {phi_k_st: 0.11758058548761659, dphi_k_st: -0.9680177599245607, bias: -0.12221669079020749}
      swing_knee: {phi_k_sw: -0.28377743969030783, dphi_k_sw: -0.16023811342565425, bias: 0.12204537030038835}
      stance_ankle: {phi_a_st: -0.1287019192849178, dphi_a_st: -0.22997711220385555, bias: 0.38340760967608023}
      swing_ankle: {phi_a_sw: -0.04737960767467755, dphi_a_sw: -0.12471166494545138, bias: 0.04952617424022025}

- generation: 517
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0227704074240247
    learning_rates: {upper_body: 0.10877388945434821, inter_leg: 0.03205394096755394, stance_knee: 0.030121125388568773, swing_knee: 0.10696068216057736, stance_ankle: 0.18795089260760245, swing_ankle: 0.3688687654692689}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.592450994023477, dphi_b: 0.6405899959904638, bias: 0.671995503356264}
      inter_leg: {phi_il: -2.108876208954002, dphi_il: 0.015015014603653143, bias: 0.6613865203645181}
      stance_knee: {phi_k_st: -2.492955045016502, dphi_k_st: -2.824704847392178, bias: 2.5471468176758547}
      swing_knee: {phi_k_sw: 0.057645766454118993, dphi_k_sw: 0.018920043391820063, bias: 0.04351777409191813}
      stance_ankle: {phi_a_st: -2.3866526565749697, dphi_a_st: -0.04616667381233881, bias: -1.0967877322187614}
      swing_ankle: {phi_a_sw: -0.6575177149983953, dphi_a_sw: -0.07302961707528345, bias: 0.045898703250810836}
    init:
      upper_body: {phi_b: 0.19527874460442007, dphi_b: 0.09836039723581855, bias: 0.053671120208452786}
      inter_leg: {phi_il: -0.20688722341005425, dphi_il: 0.3236847497324983, bias: 0.45535983270996416}
      stance_knee: {phi_k_st: 0.11649769737367148, dphi_k_st: -1.0001337760655804, bias: -0.1022067955038716}
      swing_knee: {phi_k_sw: -0.364780507729524, dphi_k_sw: -0.2507846010571504, bias: 0.11274258706331483}
      stance_ankle: {phi_a_st: -0.0855402240641013, dphi_a_st: -0.22038772264182568, bias: 0.40233912482646067}
      swing_ankle: {phi_a_sw: -0.02481619090616083, dphi_a_sw: -0.07833824624363857, bias: 0.09086045119052502}

- generation: 518
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9560722866996509
    learning_rates: {upper_body: 0.08924308482962444, inter_leg: 0.0867916419690359, stance_knee: 0.013292774350505923, swing_knee: 0.07861266024735049, stance_ankle: 0.1721077810910465, swing_ankle: 0.3920784568429369}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6004729762113166, dphi_b: 0.6337570973080167, bias: 0.6741699476693027}
      inter_leg: {phi_il: -2.1012412501730915, dphi_il: 0.020556614796789423, bias: 0.6583536578062836}
      stance_knee: {phi_k_st: -2.492035101771479, dphi_k_st: -2.8241901340706552, bias: 2.5467688464820895}
      swing_knee: {phi_k_sw: 0.054978989089581695, dphi_k_sw: 0.019749303320092167, bias: 0.03992923768789314}
      stance_ankle: {phi_a_st: -2.396459343590494, dphi_a_st: -0.04412157093263246, bias: -1.1075490054620762}
      swing_ankle: {phi_a_sw: -0.6589688677096802, dphi_a_sw: -0.05466199548847181, bias: 0.018216596336445647}
    init:
      upper_body: {phi_b: 0.2031719679549309, dphi_b: 0.09620681664447359, bias: 0.04991896970105486}
      inter_leg: {phi_il: -0.20836877966626116, dphi_il: 0.3174818065155454, bias: 0.45212898478199703}
      stance_knee: {phi_k_st: 0.1161112146382475, dphi_k_st: -1.000580648953648, bias: -0.10210387112270526}
      swing_knee: {phi_k_sw: -0.35896716504722487, dphi_k_sw: -0.2533579679088971, bias: 0.11416805159492344}
      stance_ankle: {phi_a_st: -0.0866087995126641, dphi_a_st: -0.2182862628497306, bias: 0.396905604211922}
      swing_ankle: {phi_a_sw: -0.026744671250919352, dphi_a_sw: -0.08181538477048605, bias: 0.10236911759974432}

- generation: 519
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.950780990480319
    learning_rates: {upper_body: 0.28004185620613886, inter_leg: 0.38340174108425507, stance_knee: 0.3944678421424552, swing_knee: 0.09140474853492517, stance_ankle: 0.13498547729827765, swing_ankle: 0.15974453183776666}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5971954214438493, dphi_b: 0.6676236167364227, bias: 0.6404139646648206}
      inter_leg: {phi_il: -2.0369244684136283, dphi_il: -0.03377779957746453, bias: 0.6593481855593397}
      stance_knee: {phi_k_st: -2.430845101618447, dphi_k_st: -2.8187983710935036, bias: 2.5377303621978644}
      swing_knee: {phi_k_sw: 0.033665386662481166, dphi_k_sw: -0.004168865493411304, bias: 0.03382430280522991}
      stance_ankle: {phi_a_st: -2.30517734266893, dphi_a_st: -0.04166348281154851, bias: -1.1144385833680919}
      swing_ankle: {phi_a_sw: -0.6334223215129787, dphi_a_sw: -0.15932662456880306, bias: 0.026638597480799463}
    init:
      upper_body: {phi_b: 0.12979058140858657, dphi_b: 0.11201675323747108, bias: 0.03701191629827445}
      inter_leg: {phi_il: -0.24420539073313105, dphi_il: 0.3064539197870111, bias: 0.3947910163074079}
      stance_knee: {phi_k_st: -0.008999682341364843, dphi_k_st: -0.9972511023022002, bias: -0.13212531191118337}
      swing_knee: {phi_k_sw: -0.2967258177868148, dphi_k_sw: -0.1687274721370835, bias: 0.1332069111045128}
      stance_ankle: {phi_a_st: -0.13479569051816634, dphi_a_st: -0.22451267258905014, bias: 0.4423928701450776}
      swing_ankle: {phi_a_sw: -0.03538487206377473, dphi_a_sw: -0.11072211817660457, bias: 0.0586054492902659}

- generation: 520
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0776564428445952
    learning_rates: {upper_body: 0.19234838388756456, inter_leg: 0.10902416593761372, stance_knee: 0.15928912875114826, swing_knee: 0.05281661684356759, stance_ankle: 0.2720338750810753, swing_ankle: 0.07820066644189921}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6067365356729981, dphi_b: 0.701545286495836, bias: 0.6405051798912631}
      inter_leg: {phi_il: -2.1179652992468405, dphi_il: 0.04686973993375344, bias: 0.6443333342561717}
      stance_knee: {phi_k_st: -2.4963437707652516, dphi_k_st: -2.8119435847431777, bias: 2.555932270397932}
      swing_knee: {phi_k_sw: 0.04194232086870927, dphi_k_sw: -0.001291004387028215, bias: 0.029523590357161622}
      stance_ankle: {phi_a_st: -2.318973464799802, dphi_a_st: -0.037117850929073805, bias: -1.1350087526702017}
      swing_ankle: {phi_a_sw: -0.503920534144391, dphi_a_sw: -0.09987815133937734, bias: 0.02692522514641847}
    init:
      upper_body: {phi_b: 0.05325141937386635, dphi_b: 0.014473838056722801, bias: 0.0282611144964381}
      inter_leg: {phi_il: -0.22071474752263034, dphi_il: 0.3332375669045176, bias: 0.3190984951175797}
      stance_knee: {phi_k_st: 0.07363241898542311, dphi_k_st: -0.9045091714005894, bias: -0.15066032395357462}
      swing_knee: {phi_k_sw: -0.3055014301736921, dphi_k_sw: -0.2287541368049063, bias: 0.11891698647057286}
      stance_ankle: {phi_a_st: -0.1182750896727902, dphi_a_st: -0.21343092815917022, bias: 0.4243295877863349}
      swing_ankle: {phi_a_sw: -0.24133371628129044, dphi_a_sw: -0.05415966799195777, bias: 0.060755348920195566}

- generation: 521
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.044249340695644
    learning_rates: {upper_body: 0.23745952224620803, inter_leg: 0.11431644330704155, stance_knee: 0.001895200823431406, swing_knee: 0.05295359217225668, stance_ankle: 0.022104170071035843, swing_ankle: 0.1350389842706406}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.597324510632162, dphi_b: 0.675611711655033, bias: 0.6847015703289074}
      inter_leg: {phi_il: -2.0826835116820286, dphi_il: 0.022818589174776034, bias: 0.6667619257775342}
      stance_knee: {phi_k_st: -2.4415678546367974, dphi_k_st: -2.7832646406254864, bias: 2.559252700475036}
      swing_knee: {phi_k_sw: 0.05100129301400176, dphi_k_sw: 0.005512990825990734, bias: 0.02984341710687384}
      stance_ankle: {phi_a_st: -2.3786232209295814, dphi_a_st: -0.044281990633336404, bias: -1.1028438126454543}
      swing_ankle: {phi_a_sw: -0.6171178320379213, dphi_a_sw: -0.07151282628123999, bias: 0.03443543126013845}
    init:
      upper_body: {phi_b: -0.02124792206859255, dphi_b: 0.05707505215215822, bias: -0.001590130775667235}
      inter_leg: {phi_il: -0.2202574505108368, dphi_il: 0.3285880669597895, bias: 0.39274200568142337}
      stance_knee: {phi_k_st: 0.017548974533025632, dphi_k_st: -0.9031730387664438, bias: -0.12331683703558344}
      swing_knee: {phi_k_sw: -0.3710548995146868, dphi_k_sw: -0.22770875798343443, bias: 0.13137025069672792}
      stance_ankle: {phi_a_st: -0.0970288272454554, dphi_a_st: -0.2658161426554993, bias: 0.4455073427235318}
      swing_ankle: {phi_a_sw: -0.037649316831780834, dphi_a_sw: -0.13008566018460965, bias: 0.05450857692410216}

- generation: 522
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.8916013023073454
    learning_rates: {upper_body: 0.20565483545547653, inter_leg: 0.5797262993825195, stance_knee: 0.4079238089197193, swing_knee: 0.11361142390571749, stance_ankle: 0.25081744121893973, swing_ankle: 0.37860343987865114}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6219803535411996, dphi_b: 0.6372946352513684, bias: 0.6429124022190431}
      inter_leg: {phi_il: -2.0744392357110493, dphi_il: -0.02818140669292326, bias: 0.6798293075658336}
      stance_knee: {phi_k_st: -2.4314148329929814, dphi_k_st: -2.854232911093847, bias: 2.52476468606475}
      swing_knee: {phi_k_sw: 0.04656296563163047, dphi_k_sw: 0.0028187160938965283, bias: 0.030766905241935368}
      stance_ankle: {phi_a_st: -2.32005772015183, dphi_a_st: -0.04260032492411124, bias: -1.0744657725642774}
      swing_ankle: {phi_a_sw: -0.6359990467436174, dphi_a_sw: -0.16953764416027692, bias: 0.030988031538586053}
    init:
      upper_body: {phi_b: 0.16295289752723005, dphi_b: 0.11409438340448785, bias: 0.019773652943427707}
      inter_leg: {phi_il: -0.2371177272616348, dphi_il: 0.3290015684242904, bias: 0.33143841117260175}
      stance_knee: {phi_k_st: -0.03719142664989697, dphi_k_st: -0.8934428362185332, bias: -0.09187461274966302}
      swing_knee: {phi_k_sw: -0.30279996401451953, dphi_k_sw: -0.16891806917440944, bias: 0.12502390394331508}
      stance_ankle: {phi_a_st: -0.16770054342800267, dphi_a_st: -0.22497872237839808, bias: 0.43301697245407855}
      swing_ankle: {phi_a_sw: -0.06299230380830323, dphi_a_sw: -0.1488527024172589, bias: 0.06062610464578336}

- generation: 523
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9678826178660953
    learning_rates: {upper_body: 0.19234838388756456, inter_leg: 0.41279646662645264, stance_knee: 0.48171536275136734, swing_knee: 0.05207159968906938, stance_ankle: 0.23751535093232584, swing_ankle: 0.027668036143826374}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6067365356729981, dphi_b: 0.7022652950149391, bias: 0.6858639599603162}
      inter_leg: {phi_il: -2.046479308481047, dphi_il: 0.040446843952585645, bias: 0.6443333342561717}
      stance_knee: {phi_k_st: -2.490637908725219, dphi_k_st: -2.8119435847431777, bias: 2.549286537203225}
      swing_knee: {phi_k_sw: 0.04194232086870927, dphi_k_sw: -0.00597078971409257, bias: 0.03662156252655732}
      stance_ankle: {phi_a_st: -2.2900233623454014, dphi_a_st: -0.037117850929073805, bias: -1.1362367740086448}
      swing_ankle: {phi_a_sw: -0.6548091679143473, dphi_a_sw: -0.09987815133937734, bias: 0.02810012992112441}
    init:
      upper_body: {phi_b: 0.05325141937386635, dphi_b: 0.02657259494711802, bias: 0.042266626744333124}
      inter_leg: {phi_il: -0.25391002317938255, dphi_il: 0.3578432134803714, bias: 0.3190984951175797}
      stance_knee: {phi_k_st: 0.12057769897881465, dphi_k_st: -0.9045091714005894, bias: -0.1469312855304765}
      swing_knee: {phi_k_sw: -0.3055014301736921, dphi_k_sw: -0.18060220692491324, bias: 0.13426438100809154}
      stance_ankle: {phi_a_st: -0.1489984653231553, dphi_a_st: -0.21343092815917022, bias: 0.4291435585917842}
      swing_ankle: {phi_a_sw: -0.060136775592240975, dphi_a_sw: -0.05415966799195777, bias: 0.06335480224472959}

- generation: 524
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9720188063171267
    learning_rates: {upper_body: 0.3163497767439248, inter_leg: 0.20925474526230115, stance_knee: 0.35632701762900654, swing_knee: 0.030687913080462037, stance_ankle: 0.04949126489803829, swing_ankle: 0.017833367129989224}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5979587926446424, dphi_b: 0.6697144279012441, bias: 0.6735041494886266}
      inter_leg: {phi_il: -2.041049257605482, dphi_il: 0.043701704355754795, bias: 0.6430446600770673}
      stance_knee: {phi_k_st: -2.444538536200914, dphi_k_st: -2.8124725932147903, bias: 2.533671944653517}
      swing_knee: {phi_k_sw: 0.04092392651812592, dphi_k_sw: -0.0014668990233157343, bias: 0.027095146436042758}
      stance_ankle: {phi_a_st: -2.3490643116887115, dphi_a_st: -0.04475086472051023, bias: -1.1022227215243627}
      swing_ankle: {phi_a_sw: -0.612673157370809, dphi_a_sw: -0.07612846513230048, bias: 0.0556938740401311}
    init:
      upper_body: {phi_b: 0.2124317073960969, dphi_b: 0.06940225805756355, bias: 0.020329860136012276}
      inter_leg: {phi_il: -0.26410706190873445, dphi_il: 0.34584745246410353, bias: 0.3117992946226399}
      stance_knee: {phi_k_st: 0.2304248221373647, dphi_k_st: -0.9047668463523401, bias: -0.12358750555911804}
      swing_knee: {phi_k_sw: -0.30586040843574075, dphi_k_sw: -0.22848132183500205, bias: 0.13428998808788103}
      stance_ankle: {phi_a_st: -0.07468732929690453, dphi_a_st: -0.26327733263727543, bias: 0.4479635332754451}
      swing_ankle: {phi_a_sw: -0.036015599470911853, dphi_a_sw: -0.13106999384706838, bias: 0.07976411251922527}

- generation: 525
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9270374909400125
    learning_rates: {upper_body: 0.28931312570276474, inter_leg: 0.5874512423733094, stance_knee: 0.04451529988083992, swing_knee: 0.06410604962707481, stance_ankle: 0.27301400866172326, swing_ankle: 0.36194369325875597}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5910050698059435, dphi_b: 0.7064444769224063, bias: 0.6410513575048449}
      inter_leg: {phi_il: -2.075647448134226, dphi_il: -0.04087704284003668, bias: 0.6643658175111165}
      stance_knee: {phi_k_st: -2.489783363747504, dphi_k_st: -2.8090685443158985, bias: 2.537615865200634}
      swing_knee: {phi_k_sw: 0.04157787299248941, dphi_k_sw: 0.0013214076996085075, bias: 0.0344305762108655}
      stance_ankle: {phi_a_st: -2.3070923311865115, dphi_a_st: -0.02406895260287765, bias: -1.1033349268283492}
      swing_ankle: {phi_a_sw: -0.5166509416084645, dphi_a_sw: -0.17430276665796005, bias: 0.06527100556344838}
    init:
      upper_body: {phi_b: 0.0703502679479939, dphi_b: 0.041973472479290466, bias: 0.05117420888587449}
      inter_leg: {phi_il: -0.21707156373896494, dphi_il: 0.36046304449936506, bias: 0.3691689226311264}
      stance_knee: {phi_k_st: 0.12246081727823979, dphi_k_st: -0.9049634997664382, bias: -0.09270873731704948}
      swing_knee: {phi_k_sw: -0.3049593320330531, dphi_k_sw: -0.2281238321474641, bias: 0.12326588263943203}
      stance_ankle: {phi_a_st: -0.13795299726325375, dphi_a_st: -0.20629982643835634, bias: 0.43869604687487374}
      swing_ankle: {phi_a_sw: -0.2274242612511509, dphi_a_sw: -0.15588072036210304, bias: 0.08699457739803579}

- generation: 526
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 0.9210204789135612
    learning_rates: {upper_body: 0.12050583206554075, inter_leg: 0.1452673434119972, stance_knee: 0.24317348317529747, swing_knee: 0.2186049900158877, stance_ankle: 0.367604366355415, swing_ankle: 0.2430595034025635}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.6279929907531494, dphi_b: 0.6486409529486278, bias: 0.6705660701086771}
      inter_leg: {phi_il: -2.067706814299887, dphi_il: 0.01744087471703555, bias: 0.6745696826001307}
      stance_knee: {phi_k_st: -2.491307337028932, dphi_k_st: -2.835800105765446, bias: 2.5181320441468347}
      swing_knee: {phi_k_sw: 0.0821126724820448, dphi_k_sw: -0.0026162378333940126, bias: 0.031537556949627024}
      stance_ankle: {phi_a_st: -2.3971012057796073, dphi_a_st: -0.06693429549878557, bias: -1.1405678920492925}
      swing_ankle: {phi_a_sw: -0.5346171565483742, dphi_a_sw: -0.16855181036704628, bias: 0.07525456188999946}
    init:
      upper_body: {phi_b: 0.21613275856877337, dphi_b: 0.06850035386169434, bias: 0.02735268294102183}
      inter_leg: {phi_il: -0.2940676187641564, dphi_il: 0.32530538995407693, bias: 0.4103237995524802}
      stance_knee: {phi_k_st: 0.11898393951549181, dphi_k_st: -0.9923948074693395, bias: -0.08640279008084283}
      swing_knee: {phi_k_sw: -0.3122810448090313, dphi_k_sw: -0.18149058603938434, bias: 0.14238846156890084}
      stance_ankle: {phi_a_st: -0.07960203809201424, dphi_a_st: -0.20408906179073838, bias: 0.388433076122049}
      swing_ankle: {phi_a_sw: -0.27326302209512493, dphi_a_sw: -0.08886848968026033, bias: 0.10758200492052178}

- generation: 527
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.04788023950982
    learning_rates: {upper_body: 0.19728619741195466, inter_leg: 0.004811347136216976, stance_knee: 0.030250157432300116, swing_knee: 0.1932263174979198, stance_ankle: 0.14732241827074943, swing_ankle: 0.31087465168191214}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5947537006221966, dphi_b: 0.6984150124056452, bias: 0.6742273524332034}
      inter_leg: {phi_il: -2.087165408098387, dphi_il: 0.09521472293458867, bias: 0.6528362477594183}
      stance_knee: {phi_k_st: -2.4900105662857364, dphi_k_st: -2.82415992811108, bias: 2.5487424477942993}
      swing_knee: {phi_k_sw: 0.07063594069315056, dphi_k_sw: -0.0022696037927639303, bias: 0.03980989111842583}
      stance_ankle: {phi_a_st: -2.277695652739062, dphi_a_st: -0.04420435304279539, bias: -1.1357383055439005}
      swing_ankle: {phi_a_sw: -0.6555245313860034, dphi_a_sw: -0.11058029679060405, bias: -0.026610298348712078}
    init:
      upper_body: {phi_b: 0.05719125802118197, dphi_b: 0.11931406895359747, bias: 0.032778658084290146}
      inter_leg: {phi_il: -0.2329853498990556, dphi_il: 0.3254946258256576, bias: 0.3210870468791435}
      stance_knee: {phi_k_st: 0.12189863024045627, dphi_k_st: -1.0073216123546014, bias: -0.07529913468155507}
      swing_knee: {phi_k_sw: -0.32763619711163056, dphi_k_sw: -0.23526686360512894, bias: 0.13813119351754982}
      stance_ankle: {phi_a_st: -0.12535960798811258, dphi_a_st: -0.2283209636942528, bias: 0.45500766189682235}
      swing_ankle: {phi_a_sw: 0.010997736186570134, dphi_a_sw: -0.08034185094130075, bias: 0.04545312264179004}

- generation: 528
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.039365797470329
    learning_rates: {upper_body: 0.10373908090147549, inter_leg: 0.05758983185524218, stance_knee: 0.044693520036476635, swing_knee: 0.08643098829938177, stance_ankle: 0.3209790421405918, swing_ankle: 0.2807413700235557}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5947975593946497, dphi_b: 0.6835826073931885, bias: 0.6638078625704823}
      inter_leg: {phi_il: -2.1089707885859537, dphi_il: 0.03698451886845631, bias: 0.6621187645193285}
      stance_knee: {phi_k_st: -2.4893549265408104, dphi_k_st: -2.811855850981493, bias: 2.5407713781826815}
      swing_knee: {phi_k_sw: 0.041483240349676605, dphi_k_sw: 0.0025481813118859893, bias: 0.03507969114217774}
      stance_ankle: {phi_a_st: -2.2965453758619385, dphi_a_st: -0.06639297525567774, bias: -1.161082978736634}
      swing_ankle: {phi_a_sw: -0.49314988592313636, dphi_a_sw: -0.16874850597143773, bias: 0.07797726062006301}
    init:
      upper_body: {phi_b: 0.06839778439369305, dphi_b: 0.0518503302183529, bias: 0.0733316261288671}
      inter_leg: {phi_il: -0.21621274364197232, dphi_il: 0.283939654665494, bias: 0.36933803794754627}
      stance_knee: {phi_k_st: 0.1211040838526853, dphi_k_st: -0.9059490039581451, bias: -0.09328181036063654}
      swing_knee: {phi_k_sw: -0.29718335529029094, dphi_k_sw: -0.22261711429863368, bias: 0.12763941895615283}
      stance_ankle: {phi_a_st: -0.11530048145680563, dphi_a_st: -0.21673408029173377, bias: 0.43384279736474823}
      swing_ankle: {phi_a_sw: -0.23196821630820216, dphi_a_sw: -0.1526649811098588, bias: 0.07668140255652903}

- generation: 529
  genotype: |
    # lrwalk genotype: a linear reactive controller (Solomon et al. 2012, Appendix B).
    # Networks: tau_n = sum_i W(n,i) x(i), x = scale * sensor + shift (Eq. 7).
    lrwalk_genotype: 1
    model: 2d
    mask: lpd
    output: torque
    output_scale: 100   # N m per unit of network output
    gait_initiation: true
    t_init: 1.0676149332470752
    learning_rates: {upper_body: 0.1869094685416519, inter_leg: 0.017601496646652184, stance_knee: 0.21590406887342597, swing_knee: 0.0009650903283886028, stance_ankle: 0.03596938435916283, swing_ankle: 0.29442133547322935}
    normalisation:
      phi_b: {scale: 2, shift: -0}
      phi_t_st: {scale: 1, shift: -0}
      phi_il: {scale: 0.6666666666666666, shift: -0}
      phi_k_st: {scale: 1.2732395447351628, shift: 1}
      phi_k_sw: {scale: 1.2732395447351628, shift: 1}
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
      upper_body: {phi_b: 1.5760021024371134, dphi_b: 0.6982542430341312, bias: 0.6781724681826278}
      inter_leg: {phi_il: -2.109829858762583, dphi_il: 0.02951645137214831, bias: 0.6527704598189831}
      stance_knee: {phi_k_st: -2.3957710815770454, dphi_k_st: -2.8401104324386495, bias: 2.523071092404978}
      swing_knee: {phi_k_sw: 0.026825058948402227, dphi_k_sw: 0.003774394037948332, bias: 0.03190462169880998}
      stance_ankle: {phi_a_st: -2.2909984651668696, dphi_a_st: -0.05006967302602448, bias: -1.1095821763013831}
      swing_ankle: {phi_a_sw: -0.6659492118289804, dphi_a_sw: -0.17635087545730804, bias: 0.06211153838199864}
    init:
      upper_body: {phi_b: 0.07893918493323354, dphi_b: 0.01773113416149322, bias: 0.043026340288726636}
      inter_leg: {phi_il: -0.2199407137170278, dphi_il: 0.28862110472072805, bias: 0.3795033423895833}
      stance_knee: {phi_k_st: 0.032631234143178686, dphi_k_st: -1.0039338140072225, bias: -0.08368269230820947}
      swing_knee: {phi_k_sw: -0.3787768350652031, dphi_k_sw: -0.18876990315726547, bias: 0.13579045724862393}
      stance_ankle: {phi_a_st: -0.14310632107117321, dphi_a_st: -0.2280476061390528, bias: 0.45711279724688747}
      swing_ankle: {phi_a_sw: -0.06820087216151505, dphi_a_sw: -0.18248078988137473, bias: 0.10669334894881542}

