# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment: "../chemotaxis_small.yaml"
  experiment_hash: "373425d81ba332a1"
  generation: "250"
  fitness: "17.242661896528755"
  seed: "8"
  evaluation_seed: "10203064482754906329"
elements:
  - {type: D, sign: -1, coords: [1.451112287861168, 7.221076851051533]}
  - {type: P, sign: +1, coords: [4.459159953271573, 2.0151182736533357]}
  - {type: P, sign: +1, coords: [8.087868524655084, 7.83033841359028]}
  - {type: T, sign: -1, coords: [5.9337846305983195, 7.0478908175426405]}
  - {type: D, sign: +1, coords: [0.42024113702482935, 1.174705537970584]}
  - {type: P, sign: +1, coords: [6.043837208881319, 8.62538454979048]}
  - {type: D, sign: -1, coords: [8.497561757243414, 2.3063416702021353]}
  - {type: T, sign: -1, coords: [5.114474403971626, 7.732473232881758]}
  - {type: T, sign: -1, coords: [0.9594291818078018, 4.201598265181849]}
  - {type: P, sign: +1, coords: [9.178555094651767, 4.963101412320038]}
  - {type: P, sign: -1, coords: [5.161901511119076, 0.9786725608118245]}
  - {type: P, sign: +1, coords: [0.935404772364713, 1.4382709316849396]}
  - {type: D, sign: +1, coords: [4.018562179002639, 7.126751036322443]}
  - {type: T, sign: +1, coords: [4.822541011092129, 1.0095679998075469]}
  - {type: T, sign: +1, coords: [1.8365052776119173, 3.2049548157951477]}
  - {type: P, sign: +1, coords: [1.3964754100282544, 1.7061425670636332]}
  - {type: D, sign: -1, coords: [7.366476172735823, 9.972430609741291]}
  - {type: O, role: contraction, sign: +1, coords: [6.8151100911671, 0.36884771876124844]}
  - {type: O, role: expansion, sign: +1, coords: [0.896961552599694, 5.915254238162892]}
  - {type: O, role: expansion, sign: -1, coords: [0.12325075001351399, 6.469867305897735]}
  - {type: I, role: morphogen2, sign: -1, coords: [9.047113532985717, 0.8549129960718405]}
  - {type: P, sign: -1, coords: [5.701541830041597, 4.481119143444568]}
  - {type: D, sign: +1, coords: [4.0249359492798185, 1.6874246883231407]}
  - {type: O, role: contraction, sign: -1, coords: [9.10501881783798, 0.5439377133948444]}
  - {type: T, sign: +1, coords: [5.478468852004674, 1.9135019101814876]}
  - {type: I, role: food, sign: -1, coords: [9.21440603984023, 6.392608559998169]}
  - {type: O, role: rotate_left, sign: +1, coords: [8.059233902219912, 4.744755589712955]}
  - {type: O, role: rotate_left, sign: -1, coords: [8.093564367951341, 5.176388272947187]}
  - {type: O, role: rotate_right, sign: -1, coords: [7.616107948594414, 4.309685685378214]}
  - {type: P, sign: -1, coords: [2.479152950971808, 5.1835310563632]}
  - {type: P, sign: -1, coords: [4.553538972270865, 1.847159092466104]}
  - {type: P, sign: +1, coords: [1.1636424564118308, 4.551845445404942]}
  - {type: T, sign: -1, coords: [9.542664212390653, 0.36214331648522985]}
  - {type: T, sign: -1, coords: [9.041064628242863, 1.2383150611637193]}
  - {type: D, sign: +1, coords: [5.027165325543418, 5.354705301163811]}
  - {type: T, sign: -1, coords: [4.581022337087351, 9.98380112135128]}
  - {type: O, role: division, sign: +1, coords: [4.507466414558486, 0.7432133401677251]}
  - {type: I, role: bias, sign: +1, coords: [6.388778244162577, 8.69256498965573]}
  - {type: O, role: contraction, sign: +1, coords: [8.14682664732676, 2.0832697517032175]}
  - {type: O, role: contraction, sign: +1, coords: [8.647052981774543, 0.8433060955222362]}
  - {type: D, sign: +1, coords: [8.895315975329616, 4.144447441468295]}
  - {type: T, sign: +1, coords: [3.0173007459931735, 5.148323020083177]}
  - {type: O, role: expansion, sign: -1, coords: [0.3514644008696821, 5.923614013899321]}
  - {type: O, role: expansion, sign: -1, coords: [0.14232431329102663, 5.798194400833959]}
  - {type: I, role: morphogen1, sign: -1, coords: [7.191834951476966, 2.954784764003661]}
  - {type: O, role: expansion, sign: +1, coords: [0.14232431329102663, 5.798194400833959]}
  - {type: I, role: morphogen2, sign: -1, coords: [9.047113532985717, 0.8549129960718405]}
  - {type: I, role: morphogen1, sign: -1, coords: [6.608269133132991, 3.256087060340161]}
  - {type: O, role: contraction, sign: +1, coords: [9.615268166729162, 2.0202969998241076]}
  - {type: D, sign: +1, coords: [8.318387323452638, 3.32348773698425]}
  - {type: O, role: contraction, sign: +1, coords: [8.804331605227716, 1.0406953923567832]}
  - {type: O, role: expansion, sign: +1, coords: [2.477460490084213, 6.499407268943082]}
  - {type: I, role: morphogen1, sign: +1, coords: [7.864701145869565, 3.5175311367225746]}
  - {type: O, role: expansion, sign: +1, coords: [0.4531062103287671, 6.221172967901152]}
  - {type: P, sign: +1, coords: [0.9922202927307954, 0.26647052386907377]}
  - {type: P, sign: -1, coords: [5.100612985933687, 5.243010071231977]}
  - {type: T, sign: -1, coords: [6.085071671903423, 4.830449743175035]}
  - {type: T, sign: -1, coords: [6.073769851321809, 9.047713596563147]}
  - {type: D, sign: -1, coords: [3.3030398618645016, 5.515372752992059]}
  - {type: D, sign: +1, coords: [7.395754527913236, 0.8011481315338185]}
  - {type: P, sign: +1, coords: [1.4123767054191234, 2.4557172099444244]}
  - {type: T, sign: +1, coords: [6.044067278027327, 3.726304864699972]}
  - {type: D, sign: -1, coords: [4.421981968325924, 5.753753369418353]}
  - {type: T, sign: -1, coords: [7.542479184271108, 9.54546838958289]}
