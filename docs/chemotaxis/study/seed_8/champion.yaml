# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "bb83ed61b8f7057f"
  generation: "249"
  fitness: "15.244670396231074"
  seed: "8"
  evaluation_seed: "10203064482754906329"
  program: "animat 0.1.0 (commit 0f03e901fd98)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "2"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T00:41:47Z"
elements:
  - {type: O, role: rotate_left, sign: +1, coords: [9.642376762355143, 6.2686817828036165]}
  - {type: I, role: morphogen2, sign: +1, coords: [6.099266426726349, 1.3401602470154068]}
  - {type: P, sign: +1, coords: [4.066050999772906, 8.867986037979339]}
  - {type: P, sign: -1, coords: [2.1195086184130663, 8.453256435244187]}
  - {type: T, sign: +1, coords: [9.238980746256045, 7.910410173525139]}
  - {type: T, sign: +1, coords: [2.007656683009742, 1.6581961412595192]}
  - {type: T, sign: +1, coords: [5.024549502564208, 0.45039139659200267]}
  - {type: P, sign: +1, coords: [9.406995711702734, 7.949578417387454]}
  - {type: D, sign: +1, coords: [9.107797490057948, 1.8104437605333423]}
  - {type: T, sign: +1, coords: [0.92655827501128, 4.371578295085566]}
  - {type: D, sign: -1, coords: [4.4876867888055, 0.9341999108791884]}
  - {type: P, sign: +1, coords: [9.929808862662703, 3.9267233090525604]}
  - {type: P, sign: -1, coords: [2.2069414877307323, 3.18769142756569]}
  - {type: P, sign: +1, coords: [3.181597680656302, 0.7281198891459105]}
  - {type: P, sign: -1, coords: [0.18927973171201512, 7.983878424716854]}
  - {type: P, sign: +1, coords: [0.515036133931338, 7.8204564916143475]}
  - {type: O, role: division, sign: -1, coords: [5.266068493432388, 2.6279600943039823]}
  - {type: O, role: division, sign: -1, coords: [4.9604699897802655, 2.0145338562670414]}
  - {type: O, role: contraction, sign: -1, coords: [0.4919842426753745, 0.45586292425811337]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.522139508510367, 4.699838003314197]}
  - {type: O, role: contraction, sign: +1, coords: [2.1512629119682924, 1.6524654876206162]}
  - {type: T, sign: +1, coords: [9.238980746256045, 7.910410173525139]}
  - {type: O, role: contraction, sign: +1, coords: [2.974137752704893, 1.477999438749987]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.864502405635019, 6.391396220626139]}
  - {type: P, sign: -1, coords: [0.6353947235420778, 6.637275209711089]}
  - {type: P, sign: +1, coords: [7.7891959496591126, 1.9997023107878835]}
  - {type: T, sign: +1, coords: [0.975507037852855, 7.3565691994461]}
  - {type: P, sign: -1, coords: [7.997417778931597, 2.2216115162331507]}
  - {type: P, sign: +1, coords: [7.410019181204006, 9.880716854360477]}
  - {type: D, sign: -1, coords: [9.477123289934616, 9.4435567774247]}
  - {type: P, sign: +1, coords: [9.295178538931205, 2.66352890529791]}
  - {type: O, role: contraction, sign: +1, coords: [1.7306359058733634, 1.851613696562715]}
  - {type: O, role: contraction, sign: +1, coords: [2.6430280087134475, 1.1845035471369392]}
  - {type: O, role: rotate_right, sign: -1, coords: [0.43480438067053173, 3.982434296073225]}
  - {type: O, role: rotate_right, sign: -1, coords: [1.2345659674896228, 4.267957522077358]}
  - {type: I, role: bias, sign: +1, coords: [4.265486037836852, 8.747384493022915]}
  - {type: O, role: contraction, sign: +1, coords: [2.789262595402225, 1.1443278741026008]}
  - {type: O, role: rotate_right, sign: -1, coords: [1.8647768241153275, 2.9662446120063266]}
  - {type: T, sign: +1, coords: [0.10239840913263976, 7.107385096361166]}
  - {type: D, sign: -1, coords: [4.4876867888055, 0.9341999108791884]}
  - {type: P, sign: +1, coords: [9.929808862662703, 3.9267233090525604]}
  - {type: P, sign: -1, coords: [2.2069414877307323, 3.18769142756569]}
  - {type: P, sign: +1, coords: [3.181597680656302, 0.7281198891459105]}
  - {type: P, sign: +1, coords: [0.9998482418946096, 9.120219244814594]}
  - {type: T, sign: +1, coords: [0.7585604429966113, 8.371289628737696]}
  - {type: T, sign: +1, coords: [8.895793393935845, 6.062104687565633]}
  - {type: D, sign: +1, coords: [9.543656270298927, 3.2626761240647753]}
  - {type: P, sign: +1, coords: [9.85577638111915, 5.675171364808952]}
  - {type: D, sign: +1, coords: [0.7135038955286244, 7.011941064346891]}
  - {type: P, sign: +1, coords: [8.498562719844413, 8.671409849116559]}
  - {type: O, role: expansion, sign: -1, coords: [4.805042320844889, 0.6857977305300745]}
  - {type: P, sign: +1, coords: [9.448083456869075, 5.403957967455506]}
  - {type: D, sign: -1, coords: [9.67486125190809, 3.3842963876543357]}
  - {type: D, sign: -1, coords: [3.5888708908511187, 0.14364147502257435]}
  - {type: D, sign: -1, coords: [5.159243461647764, 3.215666468683225]}
  - {type: P, sign: +1, coords: [9.890309904500873, 3.283964579346071]}
  - {type: O, role: contraction, sign: +1, coords: [1.4554792237794079, 1.4888446784537313]}
  - {type: O, role: contraction, sign: +1, coords: [2.7840296001765523, 1.068156314441117]}
  - {type: I, role: morphogen0, sign: +1, coords: [9.83618060823508, 4.067408991090657]}
  - {type: O, role: contraction, sign: +1, coords: [1.9965977208840588, 2.6106355068397353]}
  - {type: O, role: contraction, sign: +1, coords: [2.974137752704893, 1.477999438749987]}
  - {type: I, role: morphogen0, sign: +1, coords: [9.1535652567548, 4.530593223428759]}
  - {type: O, role: expansion, sign: -1, coords: [5.0454326737490245, 1.355805159246672]}
  - {type: O, role: contraction, sign: +1, coords: [2.6904161727937046, 2.251540802783404]}
  - {type: O, role: contraction, sign: +1, coords: [2.704359898004623, 2.2217144164944886]}
  - {type: O, role: contraction, sign: +1, coords: [3.655453981338126, 2.199740788789497]}
  - {type: T, sign: -1, coords: [8.573607737843178, 8.279263122088283]}
  - {type: O, role: expansion, sign: -1, coords: [5.164854498030484, 0.99565046957225]}
  - {type: O, role: expansion, sign: -1, coords: [5.172570106215292, 1.1626264401234636]}
  - {type: I, role: food, sign: -1, coords: [1.3169613617932785, 7.768867429232314]}
  - {type: P, sign: -1, coords: [0.012120462077820804, 7.152607868128697]}
  - {type: D, sign: +1, coords: [8.970772930065875, 2.145479053385264]}
  - {type: P, sign: +1, coords: [0.07457010927918262, 3.329998533531717]}
  - {type: P, sign: +1, coords: [9.468439256756598, 0.02472129531284395]}
  - {type: D, sign: +1, coords: [6.622344295374937, 8.968575814219491]}
  - {type: P, sign: -1, coords: [6.483953633935596, 9.712044895775039]}
  - {type: T, sign: +1, coords: [5.403862183745629, 3.4429461176175713]}
  - {type: P, sign: -1, coords: [8.473944196097964, 8.592625272774743]}
  - {type: T, sign: +1, coords: [6.2729000144669245, 3.878934536593492]}
  - {type: P, sign: +1, coords: [9.684525484792998, 3.103104410132195]}
  - {type: O, role: contraction, sign: +1, coords: [1.7306359058733634, 1.851613696562715]}
  - {type: O, role: contraction, sign: +1, coords: [2.789262595402225, 1.1443278741026008]}
  - {type: O, role: rotate_right, sign: -1, coords: [1.4320962654358407, 3.442600375236356]}
  - {type: O, role: rotate_right, sign: -1, coords: [1.6976955819348907, 4.286897859570716]}
  - {type: T, sign: +1, coords: [0.4458708702185906, 4.279941111853822]}
  - {type: I, role: morphogen1, sign: +1, coords: [9.214628701427076, 5.616447177852187]}
  - {type: O, role: contraction, sign: +1, coords: [1.8870627060837064, 1.9264689922425209]}
  - {type: O, role: contraction, sign: +1, coords: [2.974137752704893, 1.477999438749987]}
  - {type: O, role: rotate_right, sign: -1, coords: [0.2818849401465837, 3.7458305952265203]}
  - {type: I, role: morphogen1, sign: +1, coords: [8.738550307285829, 6.010518430483725]}
