# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "9e79725eda1cda93"
  generation: "250"
  fitness: "5.6217172575637209"
  seed: "7"
  evaluation_seed: "9287361072905614974"
  program: "animat 0.1.0 (commit 4b6a42173485)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-22T07:35:04Z"
elements:
  - {type: P, sign: -1, coords: [3.948837650961276, 8.72885179186595]}
  - {type: T, sign: +1, coords: [9.9980746660114, 5.565135516790319]}
  - {type: D, sign: -1, coords: [4.452334532671155, 2.504070925766702]}
  - {type: T, sign: +1, coords: [7.0785556138151975, 9.406297710818201]}
  - {type: D, sign: -1, coords: [2.3082646891153527, 4.733134721573878]}
  - {type: T, sign: -1, coords: [0.06630607516413889, 8.132692633659103]}
  - {type: T, sign: +1, coords: [9.420746644056328, 6.121116101364235]}
  - {type: T, sign: -1, coords: [4.802975253517355, 3.430677867040894]}
  - {type: T, sign: +1, coords: [0.38770193335859215, 3.583610557534013]}
  - {type: O, role: contraction, sign: +1, coords: [3.4098913153383617, 9.260491118278054]}
  - {type: P, sign: -1, coords: [6.871081464728781, 5.021867307112573]}
  - {type: T, sign: -1, coords: [1.177166213614601, 8.916290336339626]}
  - {type: D, sign: +1, coords: [0.5847966835818252, 5.0410845515094005]}
  - {type: T, sign: +1, coords: [0.8414447041261297, 3.1735824330380082]}
  - {type: P, sign: +1, coords: [3.6505470223346794, 6.336005479531227]}
  - {type: T, sign: -1, coords: [0.8241975309683811, 2.7186002365681152]}
  - {type: P, sign: -1, coords: [9.18857551751244, 6.706870817933388]}
  - {type: T, sign: +1, coords: [1.7422506286093844, 2.2519746924705]}
  - {type: O, role: expansion, sign: +1, coords: [6.582514397044295, 5.794383690765628]}
  - {type: O, role: contraction, sign: +1, coords: [2.4992024927864516, 9.61476455886482]}
  - {type: P, sign: +1, coords: [5.762707193541816, 4.8453790174720455]}
  - {type: O, role: contraction, sign: +1, coords: [3.4855464013010087, 9.504403678268345]}
  - {type: D, sign: -1, coords: [4.227380977086923, 6.690800840602699]}
  - {type: D, sign: +1, coords: [8.034344440258609, 6.5260515294713155]}
  - {type: T, sign: -1, coords: [2.8268346135633706, 3.5710648669055653]}
  - {type: P, sign: -1, coords: [8.797735339136029, 1.3965879779951251]}
  - {type: D, sign: -1, coords: [3.552255869335495, 2.0688299131622268]}
  - {type: T, sign: +1, coords: [4.749576535349954, 1.2642698192346606]}
  - {type: P, sign: +1, coords: [7.8375311634039715, 9.475234290737886]}
  - {type: T, sign: +1, coords: [2.3334675297708025, 2.946135474865812]}
  - {type: P, sign: +1, coords: [6.741925058134174, 2.5828128844245293]}
  - {type: T, sign: +1, coords: [8.843628283534981, 7.2480181934904495]}
  - {type: T, sign: -1, coords: [0.517477354474351, 8.42806641805582]}
  - {type: P, sign: -1, coords: [2.488272144161123, 9.71636163238239]}
  - {type: T, sign: -1, coords: [2.8851288476716195, 4.226217995537916]}
  - {type: T, sign: -1, coords: [2.488272144161123, 9.71636163238239]}
  - {type: T, sign: -1, coords: [0.9809051515445735, 4.497146617792982]}
  - {type: T, sign: +1, coords: [4.317942514536646, 0.21704584230943952]}
  - {type: I, role: morphogen0, sign: +1, coords: [5.001311600758708, 2.646542009735788]}
  - {type: D, sign: -1, coords: [9.920147128771557, 5.802001639199443]}
  - {type: P, sign: +1, coords: [0.6533540568825024, 5.575156101457241]}
  - {type: D, sign: -1, coords: [2.983669949757931, 2.1549354871784114]}
  - {type: T, sign: -1, coords: [7.133691754718287, 9.579383196050554]}
  - {type: T, sign: -1, coords: [3.6175544073630403, 9.32547982625551]}
  - {type: O, role: contraction, sign: +1, coords: [2.3392840387818223, 9.18651580563213]}
  - {type: P, sign: +1, coords: [6.590992527107467, 4.959020737511844]}
  - {type: I, role: morphogen1, sign: -1, coords: [9.030177762948604, 1.3963961580571589]}
  - {type: I, role: food, sign: +1, coords: [8.076224895051721, 2.7518388092872472]}
  - {type: P, sign: -1, coords: [2.044795510514268, 3.989185431955262]}
  - {type: P, sign: +1, coords: [9.25242348647485, 1.9578230337519995]}
  - {type: T, sign: +1, coords: [1.7881432793869183, 2.650083021085513]}
  - {type: D, sign: -1, coords: [0.7078198615878517, 5.1982492274995185]}
  - {type: O, role: contraction, sign: +1, coords: [2.4669822264278496, 9.709839631317347]}
  - {type: P, sign: -1, coords: [6.356537387519829, 4.940156997657521]}
  - {type: T, sign: -1, coords: [1.177166213614601, 8.916290336339626]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.78022730436375, 1.7860866798288961]}
  - {type: T, sign: +1, coords: [4.205861161736699, 4.210364961785339]}
  - {type: T, sign: +1, coords: [0.08140526162933182, 3.624219711047859]}
  - {type: D, sign: +1, coords: [4.579007500162051, 3.414454075227259]}
  - {type: D, sign: -1, coords: [1.1268362844566195, 3.6114975637100724]}
  - {type: O, role: contraction, sign: +1, coords: [3.455851330613701, 9.215734378252744]}
  - {type: T, sign: -1, coords: [7.383403723910959, 5.930159098168406]}
  - {type: O, role: expansion, sign: +1, coords: [7.456363095216511, 9.289369086567161]}
  - {type: P, sign: -1, coords: [2.044795510514268, 3.989185431955262]}
  - {type: P, sign: -1, coords: [8.217036179322118, 1.6653268533555954]}
  - {type: P, sign: -1, coords: [2.044795510514268, 3.989185431955262]}
  - {type: P, sign: -1, coords: [8.217036179322118, 1.6653268533555954]}
  - {type: T, sign: +1, coords: [2.4152425983142924, 9.529007287708982]}
  - {type: O, role: contraction, sign: +1, coords: [2.6503672832614287, 8.469888556882063]}
  - {type: O, role: division, sign: -1, coords: [0.571977895587451, 9.506121567068666]}
  - {type: P, sign: -1, coords: [1.0935202719249792, 7.280187649263956]}
  - {type: D, sign: +1, coords: [2.2591840048260305, 0.6782243114632605]}
  - {type: D, sign: -1, coords: [6.1802884027668465, 5.194761991123482]}
  - {type: O, role: expansion, sign: +1, coords: [6.582514397044295, 5.794383690765628]}
  - {type: O, role: contraction, sign: +1, coords: [2.4992024927864516, 9.61476455886482]}
  - {type: P, sign: +1, coords: [5.762707193541816, 4.8453790174720455]}
  - {type: O, role: contraction, sign: +1, coords: [3.4855464013010087, 9.504403678268345]}
  - {type: T, sign: -1, coords: [4.27798607824783, 4.562130522740778]}
  - {type: O, role: expansion, sign: +1, coords: [6.582514397044295, 5.794383690765628]}
  - {type: O, role: expansion, sign: +1, coords: [6.582514397044295, 5.794383690765628]}
  - {type: O, role: contraction, sign: +1, coords: [2.4992024927864516, 9.61476455886482]}
  - {type: P, sign: +1, coords: [5.762707193541816, 4.8453790174720455]}
  - {type: O, role: contraction, sign: +1, coords: [3.110929053829158, 8.862793567332577]}
  - {type: O, role: contraction, sign: +1, coords: [2.4992024927864516, 9.61476455886482]}
  - {type: P, sign: +1, coords: [5.838486495995895, 4.590281324912251]}
  - {type: O, role: contraction, sign: +1, coords: [3.504176109108117, 9.78297832536958]}
  - {type: O, role: division, sign: -1, coords: [0.16657184089239863, 9.570646438426522]}
  - {type: P, sign: +1, coords: [0.5738841598115413, 7.382849441853067]}
  - {type: D, sign: +1, coords: [2.6265385202862377, 0.3021630309978662]}
