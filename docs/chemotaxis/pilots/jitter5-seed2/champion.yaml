# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "064c0c3808580a06"
  generation: "250"
  fitness: "3.2148263919852527"
  seed: "2"
  evaluation_seed: "18427859950018902631"
  program: "animat 0.1.0 (commit 722b88d40805, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-24T21:56:32Z"
elements:
  - {type: I, role: morphogen1, sign: +1, coords: [1.711777150397603, 1.2749810791881375]}
  - {type: P, sign: -1, coords: [9.539187268701626, 0.25704566941405826]}
  - {type: T, sign: +1, coords: [7.148144646524854, 0.04326408196983922]}
  - {type: P, sign: +1, coords: [8.073568480827555, 8.695283601855682]}
  - {type: P, sign: -1, coords: [8.813130070413617, 2.245349696398031]}
  - {type: T, sign: -1, coords: [5.713651022436174, 1.8603213240876775]}
  - {type: I, role: bias, sign: -1, coords: [0.4842765003665297, 7.509583372004073]}
  - {type: T, sign: +1, coords: [4.367916969485365, 8.776697788989333]}
  - {type: P, sign: +1, coords: [3.9308184536904927, 7.116574729840588]}
  - {type: P, sign: +1, coords: [9.432634257139702, 0.3670926093745861]}
  - {type: P, sign: +1, coords: [6.460925598987995, 2.0370533795483707]}
  - {type: D, sign: -1, coords: [2.247086439341116, 4.8924721814158545]}
  - {type: O, role: contraction, sign: +1, coords: [7.208368995412738, 3.303404987530019]}
  - {type: P, sign: -1, coords: [8.823427777609533, 6.436546896281934]}
  - {type: O, role: rotate_right, sign: +1, coords: [1.1836282122325568, 1.3844813833929774]}
  - {type: I, role: morphogen2, sign: -1, coords: [5.553156247168425, 2.004393408281547]}
  - {type: O, role: division, sign: +1, coords: [7.266204160829685, 4.831725352331028]}
  - {type: O, role: expansion, sign: +1, coords: [8.643119304142843, 4.630355386875813]}
  - {type: P, sign: +1, coords: [4.970414827646201, 9.784304788737263]}
  - {type: P, sign: +1, coords: [1.0026985520306686, 1.1775404669813594]}
  - {type: P, sign: +1, coords: [1.8496990845721961, 1.2903809155653791]}
  - {type: D, sign: +1, coords: [6.494082385233612, 3.76523193603263]}
  - {type: T, sign: -1, coords: [4.443452065050891, 6.552244473386851]}
  - {type: I, role: morphogen0, sign: -1, coords: [7.089782365471384, 3.0083198081097837]}
  - {type: P, sign: +1, coords: [1.5974673898287817, 5.610798562447039]}
  - {type: P, sign: +1, coords: [5.3415919732490496, 7.851556030845945]}
  - {type: D, sign: -1, coords: [5.392178679876464, 4.349414522900068]}
  - {type: P, sign: -1, coords: [5.798279181570893, 4.300904524974611]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [1.5802293835518673, 2.0020013032704216]}
  - {type: T, sign: +1, coords: [0.0062959867495138155, 7.734667427547236]}
  - {type: P, sign: -1, coords: [5.798279181570893, 4.300904524974611]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [0.9269275591384207, 1.5732479325231927]}
  - {type: P, sign: +1, coords: [8.436337849755839, 7.1005533455813]}
  - {type: P, sign: +1, coords: [7.028422943532839, 2.8674176318549915]}
  - {type: D, sign: -1, coords: [7.158674628219185, 1.8441586360501057]}
  - {type: D, sign: +1, coords: [9.077302864590184, 8.598905656129329]}
  - {type: I, role: food, sign: +1, coords: [3.7887390780751473, 8.270121192423288]}
  - {type: T, sign: +1, coords: [8.823427777609533, 6.436546896281934]}
  - {type: O, role: rotate_left, sign: +1, coords: [5.4944691834916695, 6.114139420630367]}
  - {type: P, sign: -1, coords: [5.798279181570893, 4.300904524974611]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [1.3048623351120636, 1.333312221331304]}
  - {type: T, sign: +1, coords: [0.5242292190043201, 8.290834841001237]}
  - {type: P, sign: +1, coords: [5.548059472206085, 2.967666494542594]}
  - {type: P, sign: +1, coords: [2.617536576880912, 2.9825332424884143]}
  - {type: P, sign: +1, coords: [3.502453172958972, 1.9653243368204918]}
  - {type: D, sign: +1, coords: [0.3415295719965139, 6.994912800114222]}
  - {type: D, sign: -1, coords: [3.073034936579199, 6.199234279379774]}
  - {type: O, role: contraction, sign: +1, coords: [7.024220602757117, 3.124027891730249]}
  - {type: T, sign: -1, coords: [8.823427777609533, 6.436546896281934]}
  - {type: T, sign: -1, coords: [4.640684036695854, 4.1842955902904535]}
  - {type: O, role: expansion, sign: -1, coords: [9.888474324912124, 4.14621889842088]}
