# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "80aed5d9788ccc3a"
  generation: "250"
  fitness: "6.5179471085296781"
  seed: "7"
  evaluation_seed: "9287361072905614974"
  program: "animat 0.1.0 (commit 0f03e901fd98)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T00:41:47Z"
elements:
  - {type: P, sign: -1, coords: [3.948837650961276, 8.72885179186595]}
  - {type: P, sign: -1, coords: [9.588152256079631, 4.933831511600551]}
  - {type: D, sign: -1, coords: [4.383110746587555, 1.529480214913067]}
  - {type: D, sign: -1, coords: [2.3082646891153527, 4.733134721573878]}
  - {type: P, sign: -1, coords: [0.5679251440316535, 7.8178300674123875]}
  - {type: T, sign: +1, coords: [9.663986319640324, 7.461405096356997]}
  - {type: D, sign: +1, coords: [4.27075312249095, 2.610902600325971]}
  - {type: P, sign: -1, coords: [1.3981238397105575, 2.0386124721864123]}
  - {type: O, role: contraction, sign: +1, coords: [3.765561600253489, 9.388902427602071]}
  - {type: P, sign: -1, coords: [6.871081464728781, 5.021867307112573]}
  - {type: T, sign: -1, coords: [1.177166213614601, 8.916290336339626]}
  - {type: D, sign: +1, coords: [0.5847966835818252, 5.0410845515094005]}
  - {type: T, sign: +1, coords: [0.07118152871903716, 4.28804713514858]}
  - {type: P, sign: +1, coords: [4.024155264791448, 6.466058897435548]}
  - {type: T, sign: +1, coords: [9.876603677382715, 6.861791716609194]}
  - {type: T, sign: +1, coords: [1.142317301109546, 2.709575074629196]}
  - {type: D, sign: +1, coords: [2.936623622024011, 4.772651949201844]}
  - {type: T, sign: -1, coords: [9.36882712088692, 6.183415368409297]}
  - {type: D, sign: -1, coords: [1.7636594263357708, 4.345115680710652]}
  - {type: P, sign: -1, coords: [8.54828157775998, 2.2116708884594254]}
  - {type: D, sign: -1, coords: [4.198674795367787, 1.5665931752567148]}
  - {type: T, sign: -1, coords: [3.383972612288698, 1.7846463116885054]}
  - {type: P, sign: +1, coords: [8.21587458900618, 9.256295912267516]}
  - {type: D, sign: +1, coords: [1.8598209327370965, 4.47098793787192]}
  - {type: P, sign: +1, coords: [6.741925058134174, 2.5828128844245293]}
  - {type: D, sign: -1, coords: [9.525566942244945, 7.959094184582515]}
  - {type: T, sign: -1, coords: [0.517477354474351, 8.42806641805582]}
  - {type: P, sign: -1, coords: [2.3824039218087965, 8.922863119173279]}
  - {type: T, sign: -1, coords: [2.827212040480063, 3.7088425612121103]}
  - {type: T, sign: +1, coords: [0.06148440944788902, 9.904847603194309]}
  - {type: D, sign: -1, coords: [5.296501685283286, 8.477596481259393]}
  - {type: P, sign: -1, coords: [6.48212778815668, 0.13170250629488361]}
  - {type: I, role: morphogen0, sign: +1, coords: [5.001311600758708, 2.646542009735788]}
  - {type: P, sign: +1, coords: [0.6533540568825024, 5.575156101457241]}
  - {type: P, sign: -1, coords: [2.811930620143189, 1.8355634008209418]}
  - {type: T, sign: -1, coords: [3.6175544073630403, 9.32547982625551]}
  - {type: I, role: morphogen1, sign: -1, coords: [9.179632318143145, 1.8469763327144526]}
  - {type: I, role: food, sign: +1, coords: [6.760959491094168, 1.5046565044318907]}
  - {type: P, sign: -1, coords: [2.0787858264847956, 3.9952600055450946]}
  - {type: P, sign: +1, coords: [8.029706070824728, 0.9172068642497737]}
  - {type: T, sign: +1, coords: [1.7586563262790684, 1.6015122156392607]}
  - {type: D, sign: -1, coords: [0.7078198615878517, 5.1982492274995185]}
  - {type: O, role: rotate_right, sign: +1, coords: [7.662391821904769, 2.853642253516852]}
  - {type: O, role: contraction, sign: +1, coords: [2.6869854264211024, 9.653819674549114]}
  - {type: O, role: contraction, sign: +1, coords: [3.5184981900322825, 9.257802413623523]}
  - {type: O, role: division, sign: -1, coords: [0.5714083391657994, 9.498408325459902]}
  - {type: O, role: rotate_left, sign: -1, coords: [3.330696366040599, 0.9644372485250329]}
  - {type: O, role: expansion, sign: +1, coords: [6.238719431439673, 6.089446232583447]}
  - {type: P, sign: +1, coords: [1.1983576211511544, 5.197334038235244]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.654360515927436, 1.749299592401115]}
  - {type: O, role: expansion, sign: +1, coords: [5.911272529603269, 7.615579297497053]}
  - {type: P, sign: -1, coords: [1.9471975327427784, 4.903756991805392]}
  - {type: P, sign: -1, coords: [1.9471975327427784, 4.903756991805392]}
  - {type: P, sign: -1, coords: [8.298973170555884, 0.922539009673061]}
  - {type: P, sign: -1, coords: [2.473156265268683, 4.396701858895164]}
  - {type: T, sign: +1, coords: [2.4152425983142924, 9.529007287708982]}
  - {type: O, role: contraction, sign: +1, coords: [2.9160185357575017, 9.14908313423909]}
  - {type: O, role: contraction, sign: +1, coords: [2.8601449257115363, 9.72246895539345]}
  - {type: O, role: contraction, sign: +1, coords: [2.6875543708195275, 9.656549408744668]}
  - {type: O, role: division, sign: -1, coords: [0.7066965758312655, 9.760902462659619]}
  - {type: P, sign: -1, coords: [1.0935202719249792, 7.280187649263956]}
  - {type: D, sign: -1, coords: [1.880341593670135, 1.395148640372612]}
  - {type: D, sign: -1, coords: [6.530547872726572, 5.530420469563323]}
  - {type: O, role: contraction, sign: +1, coords: [2.420568365722242, 9.705747902509092]}
  - {type: P, sign: +1, coords: [0.9552521462625216, 7.165686377610392]}
  - {type: D, sign: +1, coords: [2.0701340046160466, 0.4784499206411436]}
  - {type: T, sign: -1, coords: [1.2288808393817015, 9.54967972086821]}
