# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "a4bade9936672df9"
  generation: "500"
  fitness: "5.5820559610468212"
  seed: "1"
  evaluation_seed: "8309407055326147811"
  program: "animat 0.1.0 (commit a52262a6d461, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-22T08:55:23Z"
elements:
  - {type: I, role: food, sign: -1, coords: [9.831455108454369, 1.70831945479127]}
  - {type: I, role: bias, sign: -1, coords: [2.2424592279950555, 5.026051055184689]}
  - {type: O, role: contraction, sign: -1, coords: [7.496468947245575, 5.281070957557103]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: D, sign: -1, coords: [9.735216273786607, 5.3549428374083865]}
  - {type: D, sign: +1, coords: [8.896304394423089, 4.690626350442447]}
  - {type: D, sign: +1, coords: [3.491310583692603, 7.973753621509196]}
  - {type: T, sign: -1, coords: [9.855155561916307, 7.311730216993446]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.59243624324992, 0.0009736733852766521]}
  - {type: P, sign: +1, coords: [2.530131714055444, 5.902073996449776]}
  - {type: T, sign: +1, coords: [3.362705291024298, 7.356507393557036]}
  - {type: P, sign: +1, coords: [9.602282281027161, 1.2649050532320854]}
  - {type: P, sign: +1, coords: [9.667652914323963, 1.2137377459001544]}
  - {type: T, sign: -1, coords: [6.657830569044314, 9.060712190385354]}
  - {type: D, sign: -1, coords: [6.678791743630668, 2.5651918006078267]}
  - {type: P, sign: -1, coords: [9.043239030076254, 5.200438099898851]}
  - {type: T, sign: +1, coords: [2.333156429780307, 6.491741053582706]}
  - {type: T, sign: -1, coords: [1.8737457927170023, 8.636506716147702]}
  - {type: I, role: morphogen2, sign: +1, coords: [5.968069474137162, 7.4689853583981405]}
  - {type: T, sign: -1, coords: [2.515554463483964, 6.786150503796027]}
  - {type: O, role: expansion, sign: +1, coords: [9.46498364236535, 0.7088814057851603]}
  - {type: D, sign: +1, coords: [5.69489075251346, 1.3248735871277821]}
  - {type: P, sign: +1, coords: [4.8987038623418515, 5.298351486071596]}
  - {type: P, sign: +1, coords: [3.786892331628487, 8.21141430157866]}
  - {type: T, sign: +1, coords: [9.763799654806634, 1.549480707179024]}
  - {type: D, sign: +1, coords: [8.825697360583828, 5.6746072575609645]}
  - {type: I, role: morphogen1, sign: -1, coords: [9.648251912098058, 1.598656744452515]}
  - {type: O, role: contraction, sign: -1, coords: [7.496468947245575, 5.281070957557103]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: D, sign: -1, coords: [9.735216273786607, 5.3549428374083865]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.942988179586774, 8.875158171597924]}
  - {type: T, sign: -1, coords: [1.6720028124280772, 4.939724952607633]}
  - {type: T, sign: +1, coords: [2.216882653246512, 2.6310923582855272]}
  - {type: O, role: expansion, sign: +1, coords: [9.544387309251348, 1.4674381104845886]}
  - {type: T, sign: +1, coords: [1.7254822458265695, 3.9565177948089967]}
  - {type: D, sign: +1, coords: [2.417278590975662, 2.890584043256604]}
  - {type: O, role: expansion, sign: +1, coords: [9.884051083508636, 1.8874382632319682]}
  - {type: O, role: expansion, sign: -1, coords: [9.017152636072232, 3.7122200678098256]}
  - {type: T, sign: +1, coords: [1.8453110789827756, 3.15281119570249]}
  - {type: O, role: contraction, sign: +1, coords: [8.218249523985472, 4.689810854206151]}
  - {type: T, sign: +1, coords: [0.8893691734192728, 1.9755218799032828]}
  - {type: D, sign: +1, coords: [0.8893691734192728, 1.9755218799032828]}
  - {type: D, sign: -1, coords: [8.662604273292951, 7.436880957787603]}
  - {type: O, role: contraction, sign: -1, coords: [7.8199500151053645, 5.0939900710471315]}
  - {type: P, sign: +1, coords: [9.17107423819984, 7.508514837770481]}
  - {type: O, role: contraction, sign: -1, coords: [7.8199500151053645, 5.0939900710471315]}
  - {type: O, role: contraction, sign: -1, coords: [7.698700375374664, 4.087537851963282]}
  - {type: P, sign: +1, coords: [1.7566127903793816, 4.518899842837642]}
  - {type: O, role: contraction, sign: -1, coords: [7.015087548966019, 5.002330173178111]}
  - {type: P, sign: +1, coords: [2.1596275060113834, 4.441148967965595]}
  - {type: O, role: contraction, sign: -1, coords: [7.902023432561475, 4.464090507348958]}
  - {type: T, sign: -1, coords: [5.0106685884731865, 1.3790867828429993]}
  - {type: P, sign: +1, coords: [5.4254519876391, 1.5666505292759447]}
  - {type: T, sign: -1, coords: [0.650835620507435, 1.85369305946418]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
  - {type: D, sign: +1, coords: [4.085226782427424, 7.00353481876189]}
  - {type: P, sign: -1, coords: [4.437605092075487, 9.275643910512134]}
  - {type: T, sign: +1, coords: [3.0397979738561482, 5.868185498222973]}
  - {type: O, role: contraction, sign: -1, coords: [7.113172660145087, 6.188402716112841]}
  - {type: T, sign: -1, coords: [0.479580078772359, 1.4768741212569398]}
  - {type: P, sign: -1, coords: [7.473345959888255, 9.780859262290937]}
  - {type: P, sign: +1, coords: [1.399832916840838, 8.500244589079857]}
  - {type: P, sign: -1, coords: [6.60151510645796, 9.279479762099449]}
  - {type: P, sign: -1, coords: [7.157128134870752, 9.671871539901572]}
  - {type: D, sign: +1, coords: [3.6212534180842213, 2.7322182304099383]}
  - {type: T, sign: -1, coords: [6.712435286352521, 5.365859228380529]}
  - {type: D, sign: -1, coords: [8.507376550304159, 6.668662908008797]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.3893345753726867, 7.583096766327425]}
  - {type: D, sign: -1, coords: [7.102187098218635, 6.176436811345323]}
  - {type: D, sign: -1, coords: [4.882681921407195, 0.09009581245932657]}
  - {type: P, sign: -1, coords: [4.5983999685170325, 2.444770596843826]}
  - {type: O, role: division, sign: -1, coords: [7.612835794264702, 6.7399915620903155]}
  - {type: O, role: rotate_left, sign: -1, coords: [4.927526002537235, 1.5983336903155068]}
