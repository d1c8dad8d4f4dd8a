# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "ce6bee65d0937808"
  generation: "250"
  fitness: "13.742369245145436"
  seed: "1"
  evaluation_seed: "2703155178905512930"
  program: "animat 0.1.0 (commit 4b52503095e4, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-24T22:22:20Z"
elements:
  - {type: I, role: food, sign: -1, coords: [8.90897303866672, 1.6048214051470058]}
  - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
  - {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}
  - {type: T, sign: -1, coords: [2.636576669057411, 2.0511386975359183]}
  - {type: T, sign: -1, coords: [6.7076742700138405, 6.312813034887813]}
  - {type: T, sign: -1, coords: [9.691656844288437, 6.8953260501970846]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: O, role: expansion, sign: -1, coords: [9.115855601473665, 2.511398554660726]}
  - {type: O, role: expansion, sign: +1, coords: [9.624853750760723, 0.8807223166567536]}
  - {type: P, sign: +1, coords: [5.639220712800696, 5.658633853506832]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.1288451519931, 9.80897572292369]}
  - {type: T, sign: -1, coords: [8.965995927707425, 1.4923120916501789]}
  - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
  - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
  - {type: T, sign: +1, coords: [6.845719475018061, 3.8667716253693127]}
  - {type: T, sign: +1, coords: [6.205713478812397, 5.04237966384014]}
  - {type: O, role: expansion, sign: +1, coords: [9.57050426710958, 0.7514621414769376]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.212586320595137, 5.103731044689365]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: P, sign: -1, coords: [9.109877642054611, 5.160207088039483]}
  - {type: O, role: contraction, sign: -1, coords: [7.416876463539835, 4.808763716626167]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.212586320595137, 5.103731044689365]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: expansion, sign: +1, coords: [9.452378295592478, 1.9382826349594198]}
  - {type: O, role: expansion, sign: +1, coords: [9.452378295592478, 1.9382826349594198]}
  - {type: I, role: morphogen2, sign: -1, coords: [3.663694233463781, 6.161509264010768]}
  - {type: D, sign: +1, coords: [1.289511324099027, 2.1636027141236607]}
  - {type: P, sign: -1, coords: [5.7486887290132405, 1.0798814024616508]}
  - {type: P, sign: +1, coords: [5.047286831658383, 0.31588261985899835]}
  - {type: P, sign: -1, coords: [3.4859833243848026, 4.560153953284721]}
  - {type: P, sign: +1, coords: [3.1786232450017384, 6.715050915720538]}
  - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.65789697172374, 0.599231886779405]}
  - {type: I, role: morphogen0, sign: -1, coords: [8.9948354994076, 9.713948715331952]}
  - {type: P, sign: +1, coords: [9.712669576520597, 1.199377016813454]}
  - {type: T, sign: +1, coords: [8.239197420138453, 6.33364220213993]}
  - {type: D, sign: +1, coords: [9.189917078807426, 9.783008742112196]}
  - {type: T, sign: -1, coords: [3.7006472164499273, 6.19718911849821]}
  - {type: P, sign: -1, coords: [9.25024774588924, 9.52655091189518]}
  - {type: T, sign: +1, coords: [0.0671788564641922, 6.432239395034658]}
  - {type: O, role: expansion, sign: -1, coords: [9.452378295592478, 1.9382826349594198]}
  - {type: O, role: expansion, sign: -1, coords: [8.825757942899836, 0.7046344221113359]}
  - {type: D, sign: +1, coords: [1.2322862998458102, 0.965800001223489]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
  - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
  - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
  - {type: O, role: expansion, sign: +1, coords: [9.452378295592478, 1.9382826349594198]}
  - {type: O, role: expansion, sign: +1, coords: [9.452378295592478, 1.9382826349594198]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: +1, coords: [5.286851496822074, 7.132324503409342]}
  - {type: T, sign: +1, coords: [6.244583460698561, 5.17260769041655]}
  - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
  - {type: P, sign: -1, coords: [5.704777521126356, 8.62302943536999]}
  - {type: P, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}
  - {type: D, sign: +1, coords: [2.656468773857957, 2.8545728003276585]}
  - {type: T, sign: -1, coords: [6.845719475018061, 3.8667716253693127]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: T, sign: -1, coords: [6.244583460698561, 5.17260769041655]}
  - {type: P, sign: -1, coords: [6.452943692801239, 9.859598533136365]}
  - {type: O, role: expansion, sign: +1, coords: [9.57050426710958, 0.7514621414769376]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: O, role: contraction, sign: -1, coords: [7.383476311150499, 4.8980544407860185]}
  - {type: P, sign: -1, coords: [1.6872658278893078, 8.669162229940284]}
  - {type: P, sign: -1, coords: [6.9635578593898515, 9.679087345436006]}
  - {type: P, sign: -1, coords: [7.171553283289184, 9.369402473113432]}
  - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
  - {type: T, sign: -1, coords: [7.727790601803755, 4.9951879042331875]}
  - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.0520827416032086, 7.2050452570662795]}
  - {type: T, sign: +1, coords: [7.175620572043025, 4.851149287315261]}
  - {type: T, sign: +1, coords: [2.8883015000310452, 1.3508226300473392]}
  - {type: P, sign: -1, coords: [5.234780026395303, 1.6260707737181368]}
  - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
  - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
