# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "a4bade9936672df9"
  generation: "250"
  fitness: "6.2191063062259015"
  seed: "1"
  evaluation_seed: "2703155178905512930"
  program: "animat 0.1.0 (commit d3da7038c55f)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-22T06:01:50Z"
elements:
  - {type: I, role: food, sign: -1, coords: [9.831455108454369, 1.70831945479127]}
  - {type: I, role: bias, sign: -1, coords: [2.2424592279950555, 5.026051055184689]}
  - {type: O, role: contraction, sign: -1, coords: [7.479911182352304, 5.0867261160580695]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: T, sign: -1, coords: [9.857981791642235, 6.02861360808184]}
  - {type: D, sign: +1, coords: [2.999501256320181, 7.609747984303855]}
  - {type: T, sign: +1, coords: [9.838869380188049, 5.850462754553691]}
  - {type: P, sign: -1, coords: [1.0804217180159148, 6.113702000728418]}
  - {type: O, role: expansion, sign: +1, coords: [9.712591657973482, 1.5460401283041036]}
  - {type: T, sign: -1, coords: [2.6886058222378, 4.002175984572347]}
  - {type: O, role: contraction, sign: -1, coords: [7.339475443967024, 4.932705267922367]}
  - {type: P, sign: -1, coords: [7.412797074523281, 7.444587621138611]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.59243624324992, 0.0009736733852766521]}
  - {type: P, sign: +1, coords: [2.3857054987607227, 6.451990966352978]}
  - {type: D, sign: -1, coords: [2.879844319781997, 7.5608827720011655]}
  - {type: T, sign: -1, coords: [8.804266772465889, 4.886136027052089]}
  - {type: I, role: morphogen0, sign: +1, coords: [9.916747530511033, 9.307845519418008]}
  - {type: T, sign: +1, coords: [2.4201775546610618, 6.911809194715141]}
  - {type: P, sign: +1, coords: [9.602282281027161, 1.2649050532320854]}
  - {type: P, sign: +1, coords: [9.667652914323963, 1.2137377459001544]}
  - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
  - {type: T, sign: +1, coords: [6.342873996054473, 2.6839100676078647]}
  - {type: P, sign: -1, coords: [7.511960732022028, 5.068173443867132]}
  - {type: T, sign: -1, coords: [2.1736015820021457, 6.959560337094765]}
  - {type: T, sign: -1, coords: [2.6878329516517088, 9.522173100502123]}
  - {type: I, role: morphogen2, sign: +1, coords: [5.758312312675089, 7.1759547267172925]}
  - {type: P, sign: -1, coords: [5.076656178226675, 4.446993136392565]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.942727901786743, 9.846157613936654]}
  - {type: D, sign: +1, coords: [7.1195630941899095, 6.566309379209431]}
  - {type: T, sign: -1, coords: [4.711273779018788, 1.1011657814908271]}
  - {type: P, sign: +1, coords: [4.8987038623418515, 5.298351486071596]}
  - {type: P, sign: +1, coords: [3.8199720734957685, 7.943263393264582]}
  - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
  - {type: D, sign: +1, coords: [8.825697360583828, 5.6746072575609645]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.348274946906363, 8.843074311264756]}
  - {type: P, sign: +1, coords: [9.602282281027161, 1.2649050532320854]}
  - {type: D, sign: -1, coords: [0.9493398752326032, 6.165131271707201]}
  - {type: P, sign: +1, coords: [9.114663319097088, 9.336286135722055]}
  - {type: O, role: expansion, sign: -1, coords: [9.062901159566351, 2.8172808572952377]}
  - {type: T, sign: -1, coords: [1.3455807053590867, 5.325555574281587]}
  - {type: D, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: -1, coords: [1.0804217180159148, 6.113702000728418]}
  - {type: O, role: expansion, sign: +1, coords: [9.712591657973482, 1.5460401283041036]}
  - {type: T, sign: -1, coords: [2.6886058222378, 4.002175984572347]}
  - {type: O, role: contraction, sign: +1, coords: [7.791419205614794, 4.982061898104063]}
  - {type: D, sign: -1, coords: [1.1577786575804758, 4.134932365545148]}
  - {type: O, role: contraction, sign: -1, coords: [7.083137154968014, 5.508298547985673]}
  - {type: T, sign: -1, coords: [3.652263156485775, 1.095620096229358]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
  - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
  - {type: P, sign: +1, coords: [5.863751648461733, 9.02365525220258]}
  - {type: T, sign: +1, coords: [0.6417729457467161, 5.694599561305846]}
  - {type: D, sign: +1, coords: [1.1330267109084389, 6.1664168446269185]}
  - {type: O, role: expansion, sign: +1, coords: [9.20509758912697, 0.789978321066231]}
  - {type: D, sign: -1, coords: [3.6321049430415395, 1.2756519983185388]}
  - {type: O, role: contraction, sign: -1, coords: [8.43641899378735, 6.231398032071467]}
  - {type: T, sign: -1, coords: [2.149200962232375, 3.236396642389569]}
  - {type: T, sign: -1, coords: [1.6966047303883292, 2.282026930554247]}
  - {type: P, sign: -1, coords: [7.558643907263796, 9.941036900807557]}
  - {type: P, sign: +1, coords: [1.3525802825256785, 9.524065977138871]}
  - {type: P, sign: -1, coords: [6.60151510645796, 9.279479762099449]}
  - {type: P, sign: -1, coords: [6.7679050298341, 9.659100942029355]}
  - {type: D, sign: +1, coords: [3.614071183442188, 2.700282178718212]}
  - {type: T, sign: -1, coords: [6.712435286352521, 5.365859228380529]}
  - {type: D, sign: -1, coords: [8.507376550304159, 6.668662908008797]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.7607534299712655, 6.925725857351881]}
  - {type: P, sign: +1, coords: [6.713425332750472, 5.339828842626559]}
  - {type: D, sign: +1, coords: [3.1507192056669093, 1.005079859876778]}
  - {type: D, sign: -1, coords: [5.614463078711851, 1.3548311582083763]}
  - {type: O, role: division, sign: -1, coords: [8.062466843202625, 6.1262441609894545]}
  - {type: D, sign: +1, coords: [4.027724360059019, 5.861087550727291]}
  - {type: O, role: rotate_left, sign: -1, coords: [4.063422810165214, 2.885102963868076]}
