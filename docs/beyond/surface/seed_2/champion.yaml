# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "891527da36cec5bc"
  generation: "250"
  fitness: "7.2815252119521947"
  seed: "2"
  evaluation_seed: "18427859950018902631"
  champion_since: "250"
  placements: "generation"
  program: "animat 0.1.0 (commit a3240cff8d63)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T14:31:12Z"
elements:
  - {type: I, role: morphogen1, sign: +1, coords: [0.8082818715923664, 0.5757339636775298]}
  - {type: T, sign: +1, coords: [9.564942387460468, 2.433728329801446]}
  - {type: P, sign: -1, coords: [8.201120194749489, 0.31369639755666756]}
  - {type: T, sign: +1, coords: [4.617271558606647, 3.495204849981565]}
  - {type: P, sign: +1, coords: [4.3524154511709, 3.445843559692151]}
  - {type: D, sign: +1, coords: [8.996396929888041, 8.123384583427447]}
  - {type: P, sign: -1, coords: [8.97462313069869, 3.457510407962162]}
  - {type: P, sign: -1, coords: [8.90417921681716, 3.538598072587813]}
  - {type: P, sign: -1, coords: [6.204914416657843, 4.141606927268324]}
  - {type: T, sign: -1, coords: [7.87532980171285, 0.10897482656751167]}
  - {type: T, sign: +1, coords: [2.3770725399989923, 0.5039185940995736]}
  - {type: T, sign: -1, coords: [3.792330544397217, 9.131113896168458]}
  - {type: O, role: contraction, sign: +1, coords: [6.566425644549877, 4.827087764103229]}
  - {type: P, sign: -1, coords: [1.9850414220578982, 2.840661666046338]}
  - {type: I, role: bias, sign: -1, coords: [0.644393401701232, 7.58706942336024]}
  - {type: D, sign: +1, coords: [6.564151346236944, 2.5328636412100725]}
  - {type: D, sign: +1, coords: [3.781054162412593, 5.277706978899525]}
  - {type: O, role: rotate_right, sign: -1, coords: [2.1242217037895506, 1.1264171989865952]}
  - {type: I, role: morphogen2, sign: +1, coords: [5.071682620022097, 1.4850273804327907]}
  - {type: O, role: division, sign: +1, coords: [7.543785506522439, 4.531706004360125]}
  - {type: O, role: expansion, sign: -1, coords: [8.72995426073013, 2.834666177376946]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: P, sign: +1, coords: [0.5864470478046484, 1.4045746546978215]}
  - {type: P, sign: -1, coords: [8.955578605447997, 2.714659622527004]}
  - {type: D, sign: +1, coords: [6.494082385233612, 3.76523193603263]}
  - {type: T, sign: -1, coords: [3.1699949506291065, 7.411437579421469]}
  - {type: I, role: morphogen0, sign: -1, coords: [6.720682891480032, 4.246451090682759]}
  - {type: T, sign: +1, coords: [0.4389318031495222, 2.9143702657011015]}
  - {type: T, sign: -1, coords: [9.394138660543234, 6.618328746690907]}
  - {type: P, sign: +1, coords: [5.798279181570893, 4.300904524974611]}
  - {type: P, sign: +1, coords: [7.652466602126649, 0.8835572340300066]}
  - {type: P, sign: -1, coords: [1.1646155801313567, 6.902308514455089]}
  - {type: D, sign: +1, coords: [2.266979512813225, 1.7842670349452008]}
  - {type: P, sign: +1, coords: [1.7514012330175435, 0.013891947366751367]}
  - {type: T, sign: +1, coords: [0.75969324856806, 8.135237738508792]}
  - {type: P, sign: +1, coords: [8.145934261326738, 1.011187136171866]}
  - {type: P, sign: +1, coords: [8.396677078166508, 1.130664069087855]}
  - {type: P, sign: +1, coords: [7.925598460977265, 7.586260192650361]}
  - {type: P, sign: -1, coords: [7.788025423865429, 2.8740406000970413]}
  - {type: T, sign: -1, coords: [6.3833623511857285, 1.9130352583982064]}
  - {type: D, sign: +1, coords: [8.550469987660792, 9.157766405689376]}
  - {type: I, role: food, sign: -1, coords: [3.921720482016732, 9.318184351966268]}
  - {type: O, role: contraction, sign: +1, coords: [6.760136711695879, 4.41570199937745]}
  - {type: O, role: rotate_left, sign: -1, coords: [6.000566069083605, 5.540252421565116]}
  - {type: D, sign: +1, coords: [4.425324167061048, 4.257902538935005]}
  - {type: O, role: contraction, sign: +1, coords: [6.980361296165838, 4.589356516314377]}
  - {type: O, role: contraction, sign: +1, coords: [6.760136711695879, 4.41570199937745]}
  - {type: O, role: contraction, sign: +1, coords: [6.8153202667822965, 4.807611325853235]}
  - {type: P, sign: +1, coords: [6.281710035257973, 2.650959093808996]}
  - {type: P, sign: -1, coords: [3.5046256194244996, 3.8684250189752922]}
  - {type: P, sign: -1, coords: [3.4161979217644713, 3.8724177836103295]}
  - {type: D, sign: +1, coords: [3.866531341368743, 2.6830864978675715]}
  - {type: D, sign: +1, coords: [0.39678342907844005, 6.890021758718329]}
  - {type: T, sign: -1, coords: [4.425324167061048, 4.257902538935005]}
  - {type: O, role: contraction, sign: +1, coords: [6.980361296165838, 4.589356516314377]}
  - {type: O, role: contraction, sign: +1, coords: [6.760136711695879, 4.41570199937745]}
  - {type: O, role: contraction, sign: +1, coords: [6.980361296165838, 4.589356516314377]}
  - {type: O, role: contraction, sign: +1, coords: [6.993121601397318, 3.6232054277336174]}
  - {type: P, sign: +1, coords: [9.794000537989369, 7.110361873560992]}
  - {type: D, sign: -1, coords: [4.640684036695854, 4.1842955902904535]}
  - {type: T, sign: +1, coords: [2.3770725399989923, 0.5039185940995736]}
  - {type: T, sign: -1, coords: [3.792330544397217, 9.131113896168458]}
  - {type: O, role: contraction, sign: +1, coords: [6.566425644549877, 4.827087764103229]}
  - {type: P, sign: +1, coords: [9.825855791059736, 7.079389153133279]}
