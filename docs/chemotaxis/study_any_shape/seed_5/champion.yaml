# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "24dfb4c116e2f555"
  generation: "250"
  fitness: "3.9660278948280374"
  seed: "5"
  evaluation_seed: "2215061500101416316"
  program: "animat 0.1.0 (commit 4b6a42173485)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-22T07:23:41Z"
elements:
  - {type: P, sign: +1, coords: [6.182727849168554, 7.31041447003786]}
  - {type: P, sign: -1, coords: [2.894026086248317, 7.626400916578359]}
  - {type: T, sign: -1, coords: [4.367604701443588, 4.109614941931762]}
  - {type: T, sign: +1, coords: [8.846103679825696, 4.279085799852241]}
  - {type: I, role: food, sign: +1, coords: [8.090758516285572, 6.562732059340464]}
  - {type: D, sign: -1, coords: [5.670470882265104, 9.795293455869778]}
  - {type: P, sign: -1, coords: [4.7443142162317065, 8.791679429509431]}
  - {type: P, sign: +1, coords: [7.174072571797957, 0.4073434784248007]}
  - {type: T, sign: +1, coords: [2.5915512332099344, 4.464880967478014]}
  - {type: P, sign: +1, coords: [6.715416752433638, 7.578208169108118]}
  - {type: P, sign: -1, coords: [2.9496119510441554, 7.481676716730626]}
  - {type: T, sign: -1, coords: [5.344495608921573, 4.164445616741788]}
  - {type: T, sign: +1, coords: [8.943980877424412, 6.2331541830012815]}
  - {type: D, sign: +1, coords: [5.557859987827705, 8.626114452756067]}
  - {type: P, sign: +1, coords: [1.4325874747231448, 6.617806071458922]}
  - {type: P, sign: +1, coords: [5.30447163879152, 0.7070426541760959]}
  - {type: P, sign: +1, coords: [1.363195194282892, 1.2781825824657398]}
  - {type: T, sign: -1, coords: [1.5357064917809065, 6.650087202549146]}
  - {type: I, role: morphogen1, sign: -1, coords: [4.844683448287859, 1.2571091755509176]}
  - {type: O, role: contraction, sign: -1, coords: [4.153843926588431, 4.0334114825915295]}
  - {type: D, sign: -1, coords: [0.6508632026707235, 7.627497802512944]}
  - {type: O, role: contraction, sign: -1, coords: [3.996038228891946, 4.350562139253977]}
  - {type: P, sign: -1, coords: [6.931915295009835, 7.576264207561082]}
  - {type: T, sign: -1, coords: [9.126013347997713, 3.467225046386567]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: T, sign: +1, coords: [9.207624962599013, 3.460778712275069]}
  - {type: O, role: contraction, sign: -1, coords: [4.612668534709433, 3.925400729477051]}
  - {type: O, role: contraction, sign: +1, coords: [4.036570586275062, 4.522556348665058]}
  - {type: O, role: contraction, sign: -1, coords: [3.855888160555625, 4.396471447290666]}
  - {type: P, sign: -1, coords: [3.951247434385999, 7.597774341391812]}
  - {type: T, sign: -1, coords: [4.091176961175237, 3.5791409420918368]}
  - {type: T, sign: +1, coords: [8.486855720381092, 4.679310321824769]}
  - {type: P, sign: +1, coords: [0.9855919054335966, 6.368107499404422]}
  - {type: I, role: morphogen2, sign: -1, coords: [0.8503706036282646, 9.016764471360414]}
  - {type: O, role: contraction, sign: -1, coords: [4.0411863795255805, 3.837452933448489]}
  - {type: O, role: contraction, sign: -1, coords: [4.0411863795255805, 3.837452933448489]}
  - {type: O, role: contraction, sign: -1, coords: [4.203128408802921, 4.133814957339739]}
  - {type: O, role: contraction, sign: -1, coords: [3.303093112327731, 2.461930484673665]}
  - {type: O, role: contraction, sign: -1, coords: [4.203128408802921, 4.133814957339739]}
  - {type: D, sign: -1, coords: [3.6741821176805645, 6.925628785389901]}
  - {type: O, role: expansion, sign: +1, coords: [0.48025789401692887, 9.50705335252045]}
  - {type: P, sign: -1, coords: [9.557191278738047, 6.193722298939837]}
  - {type: P, sign: -1, coords: [4.463259416077952, 1.7193261935668158]}
  - {type: P, sign: -1, coords: [5.678541408595418, 3.7562227653915037]}
  - {type: T, sign: -1, coords: [1.8830089190433363, 6.171211007764979]}
  - {type: P, sign: -1, coords: [9.317907847290734, 2.726580932382556]}
  - {type: O, role: contraction, sign: -1, coords: [4.335711060413545, 4.209580642614986]}
  - {type: T, sign: -1, coords: [7.744131058930196, 6.943569256998161]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: I, role: morphogen1, sign: -1, coords: [4.773456320812328, 0.3249638898781296]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: D, sign: -1, coords: [3.7450571202142653, 1.0959045587887704]}
  - {type: D, sign: -1, coords: [3.3686154384176263, 0.3077703392753577]}
  - {type: O, role: contraction, sign: -1, coords: [3.5322567083046703, 2.9724888080143437]}
  - {type: P, sign: -1, coords: [8.226365714569544, 1.2564480449225923]}
  - {type: D, sign: +1, coords: [0.4077140188834484, 6.450233443769603]}
  - {type: P, sign: +1, coords: [5.092280992072955, 7.1418798639798595]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: D, sign: +1, coords: [4.656678075311696, 4.259294396941836]}
  - {type: O, role: contraction, sign: -1, coords: [3.5322567083046703, 2.9724888080143437]}
  - {type: P, sign: -1, coords: [8.226365714569544, 1.2564480449225923]}
  - {type: D, sign: +1, coords: [0.5389066970548702, 6.3991233373953795]}
  - {type: P, sign: +1, coords: [5.092280992072955, 7.1418798639798595]}
  - {type: D, sign: +1, coords: [1.4140576178327957, 7.123078117658942]}
  - {type: D, sign: +1, coords: [7.8208488468058315, 1.353055363932456]}
  - {type: O, role: division, sign: +1, coords: [7.465163387940539, 1.8664526059673163]}
  - {type: T, sign: +1, coords: [3.0917662487363704, 0.32924129277369185]}
  - {type: O, role: contraction, sign: -1, coords: [4.003146814249067, 4.132251222537979]}
  - {type: P, sign: -1, coords: [6.439866909959786, 5.891910675813756]}
  - {type: O, role: contraction, sign: -1, coords: [3.970879147789795, 3.3371471592216193]}
  - {type: T, sign: -1, coords: [9.207624962599013, 3.460778712275069]}
  - {type: O, role: contraction, sign: -1, coords: [4.612668534709433, 3.925400729477051]}
  - {type: O, role: contraction, sign: -1, coords: [4.070011435545063, 3.759163638356422]}
  - {type: T, sign: +1, coords: [7.238298430788749, 8.278479201426402]}
  - {type: O, role: contraction, sign: -1, coords: [5.133487624587567, 4.358028535450292]}
  - {type: O, role: contraction, sign: -1, coords: [3.8623320988392162, 4.364116569778319]}
  - {type: O, role: contraction, sign: -1, coords: [4.277722086166198, 4.9579983647660315]}
  - {type: O, role: contraction, sign: -1, coords: [3.5936733414324515, 5.348606816189964]}
  - {type: O, role: contraction, sign: -1, coords: [4.016129868267259, 3.7377814443494164]}
  - {type: D, sign: +1, coords: [8.473800042517572, 4.525471634487022]}
  - {type: I, role: bias, sign: +1, coords: [6.3825387670836875, 7.792535460363535]}
  - {type: O, role: contraction, sign: -1, coords: [3.7928224889257844, 3.2477546050893427]}
  - {type: T, sign: -1, coords: [9.399526783231348, 2.4639258759122775]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: O, role: contraction, sign: -1, coords: [3.7928224889257844, 3.2477546050893427]}
  - {type: O, role: contraction, sign: -1, coords: [4.748428224447676, 4.657812125308722]}
  - {type: O, role: contraction, sign: -1, coords: [3.6755464094836277, 4.202437413964605]}
  - {type: T, sign: +1, coords: [9.726355822152328, 2.8668243444143986]}
  - {type: P, sign: +1, coords: [9.2468918856713, 2.9645969453668335]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: O, role: contraction, sign: -1, coords: [3.7928224889257844, 3.2477546050893427]}
  - {type: O, role: contraction, sign: -1, coords: [4.254923671282951, 4.256834864072424]}
  - {type: O, role: contraction, sign: -1, coords: [4.254923671282951, 4.256834864072424]}
  - {type: O, role: contraction, sign: -1, coords: [3.0083489497452827, 3.5398566750794744]}
  - {type: T, sign: -1, coords: [7.454686711091512, 8.392602575777227]}
  - {type: T, sign: +1, coords: [6.907429664637772, 9.153378987542425]}
  - {type: O, role: contraction, sign: -1, coords: [4.315871917762704, 3.9588394974624355]}
  - {type: T, sign: -1, coords: [6.439866909959786, 5.891910675813756]}
  - {type: O, role: contraction, sign: -1, coords: [3.970879147789795, 3.3371471592216193]}
  - {type: O, role: contraction, sign: -1, coords: [3.8623320988392162, 4.364116569778319]}
  - {type: O, role: contraction, sign: -1, coords: [4.363665802880055, 4.42648786825516]}
  - {type: T, sign: -1, coords: [7.5991409178908045, 8.41367105277379]}
