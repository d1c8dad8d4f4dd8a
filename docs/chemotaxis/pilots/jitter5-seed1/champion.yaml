# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "40e5be1cf1da9055"
  generation: "250"
  fitness: "2.7417370321138836"
  seed: "1"
  evaluation_seed: "2703155178905512930"
  program: "animat 0.1.0 (commit 722b88d40805, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-24T21:56:32Z"
elements:
  - {type: I, role: food, sign: -1, coords: [8.67364932861284, 2.307031690444192]}
  - {type: I, role: bias, sign: -1, coords: [1.4645294130397946, 4.6197904163391215]}
  - {type: O, role: contraction, sign: +1, coords: [4.618269206485455, 6.907511079965324]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: -1, coords: [3.180690741496387, 9.967673999920825]}
  - {type: T, sign: +1, coords: [8.318959815397283, 7.67522667270116]}
  - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
  - {type: T, sign: -1, coords: [4.01343442368366, 4.389432526911324]}
  - {type: T, sign: -1, coords: [4.62002567127481, 3.7175917302573303]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.69447405164997, 9.899114007730157]}
  - {type: P, sign: +1, coords: [9.74375144503008, 0.7723556356921457]}
  - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
  - {type: T, sign: +1, coords: [6.845719475018061, 3.8667716253693127]}
  - {type: P, sign: +1, coords: [7.220020317396366, 4.976920462057517]}
  - {type: P, sign: -1, coords: [0.2864333048649566, 8.295102709836387]}
  - {type: T, sign: +1, coords: [3.0751343964576683, 8.278783409991004]}
  - {type: D, sign: +1, coords: [9.1038493696408, 6.189353796902793]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.606576963286125, 6.980797669715853]}
  - {type: D, sign: -1, coords: [7.310880007782805, 4.8294039335189085]}
  - {type: D, sign: -1, coords: [1.9112296456276523, 2.388122253192523]}
  - {type: D, sign: -1, coords: [5.905360519009407, 1.1716070917745989]}
  - {type: P, sign: -1, coords: [4.213913941741989, 5.165904389831935]}
  - {type: P, sign: +1, coords: [3.7111223615938873, 6.797576669070185]}
  - {type: T, sign: +1, coords: [9.363359323616343, 0.881611206892442]}
  - {type: T, sign: +1, coords: [8.70598771847954, 5.730848182486651]}
  - {type: D, sign: +1, coords: [1.1192743072321454, 5.445897698517841]}
  - {type: O, role: expansion, sign: +1, coords: [9.374904498354715, 1.3458860720428922]}
  - {type: O, role: expansion, sign: +1, coords: [9.344929623266975, 0.8555498707675853]}
  - {type: T, sign: +1, coords: [6.7380445052921, 0.7706368954480602]}
  - {type: P, sign: -1, coords: [3.45059512111122, 3.8016095269351]}
  - {type: P, sign: +1, coords: [2.9203768530281096, 7.331097934709343]}
  - {type: P, sign: -1, coords: [7.480438604075835, 9.300303316406946]}
  - {type: P, sign: +1, coords: [0.43942259246876225, 5.616673457562725]}
  - {type: D, sign: +1, coords: [1.9112183940685836, 2.6066620470732227]}
  - {type: T, sign: +1, coords: [3.2050051431646986, 0.4119492241026257]}
  - {type: O, role: rotate_right, sign: +1, coords: [6.85390485356107, 5.207143638685896]}
  - {type: D, sign: -1, coords: [0.9728893233355145, 4.5302245449330325]}
  - {type: O, role: rotate_right, sign: +1, coords: [5.85920196201541, 6.770278174159977]}
  - {type: P, sign: -1, coords: [8.177530928197875, 5.241967195045845]}
  - {type: D, sign: +1, coords: [0.22415337860700363, 5.241120619812051]}
  - {type: O, role: expansion, sign: +1, coords: [9.57926598995002, 1.5698691925671349]}
  - {type: D, sign: +1, coords: [6.099927473291429, 0.7446047809894926]}
  - {type: D, sign: +1, coords: [9.322925790241587, 3.3445972032275013]}
  - {type: O, role: rotate_right, sign: -1, coords: [4.6428449080295975, 6.393402482371249]}
  - {type: P, sign: -1, coords: [7.293001283534116, 8.590710971026672]}
  - {type: T, sign: +1, coords: [1.0733424152203597, 0.8559754497956976]}
  - {type: D, sign: -1, coords: [2.1789064259814066, 2.4814795779657004]}
  - {type: T, sign: -1, coords: [0.4050109695187889, 0.14848406361066152]}
  - {type: P, sign: -1, coords: [7.286036032202232, 9.901338288483172]}
  - {type: P, sign: -1, coords: [7.04715457897144, 8.728839723721475]}
  - {type: D, sign: -1, coords: [3.7051807917744037, 3.280170840906079]}
  - {type: T, sign: -1, coords: [7.815550217604418, 5.4660270593498765]}
  - {type: T, sign: +1, coords: [4.876298679502669, 0.1478554597769683]}
  - {type: P, sign: -1, coords: [6.367900745522944, 6.95976873602866]}
  - {type: T, sign: -1, coords: [4.462214777914468, 1.5342097689286245]}
  - {type: D, sign: -1, coords: [9.275816431366685, 5.920260826019751]}
  - {type: T, sign: -1, coords: [4.604088948150582, 6.787216798263998]}
  - {type: T, sign: -1, coords: [0.11164228507443497, 5.213266793819103]}
  - {type: O, role: division, sign: +1, coords: [8.549549245986524, 6.82901812721108]}
  - {type: O, role: rotate_left, sign: +1, coords: [4.4380263980575165, 1.3766054271471828]}
