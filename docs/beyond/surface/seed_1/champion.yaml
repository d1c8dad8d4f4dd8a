# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "cedb34a6a82f28cf"
  generation: "100"
  fitness: "5.1599680092014832"
  seed: "1"
  evaluation_seed: "7482168020118480477"
  champion_since: "96"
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
  - {type: I, role: food, sign: -1, coords: [8.403153757289534, 0.8254104820852799]}
  - {type: I, role: bias, sign: -1, coords: [2.1534028836187047, 5.4338752226916744]}
  - {type: T, sign: +1, coords: [6.742610075456865, 5.607561498385746]}
  - {type: O, role: contraction, sign: +1, coords: [6.554717590497251, 5.003939361814246]}
  - {type: P, sign: -1, coords: [3.1473916140833853, 3.838199157526544]}
  - {type: P, sign: +1, coords: [5.38728166446228, 6.951869077173743]}
  - {type: T, sign: +1, coords: [9.000824869993362, 6.801322911539617]}
  - {type: D, sign: +1, coords: [4.218864426876114, 7.300365791296606]}
  - {type: T, sign: +1, coords: [8.999541609961389, 5.352919445814455]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.99183324128839, 9.229400782015645]}
  - {type: P, sign: +1, coords: [7.45791389159458, 8.91016357394912]}
  - {type: T, sign: -1, coords: [4.185233073060028, 4.719144816353709]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.523469277643283, 9.205245420371757]}
  - {type: T, sign: +1, coords: [4.726878253812877, 4.627532646964353]}
  - {type: P, sign: -1, coords: [3.3641837698509103, 8.270590791397225]}
  - {type: D, sign: -1, coords: [9.746714651754623, 6.969233489866388]}
  - {type: I, role: morphogen2, sign: +1, coords: [4.784347573986676, 6.732844858676018]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.472210874339217, 9.688952584294789]}
  - {type: P, sign: +1, coords: [9.338177393857531, 0.350927631950377]}
  - {type: T, sign: -1, coords: [7.2847632765940284, 9.651586457954107]}
  - {type: D, sign: +1, coords: [7.1157519073128555, 5.152151633796295]}
  - {type: D, sign: +1, coords: [7.10144184145385, 4.857933202326269]}
  - {type: P, sign: -1, coords: [7.242517255718816, 5.461846159243228]}
  - {type: D, sign: -1, coords: [0.7604091175673255, 8.364812930108425]}
  - {type: P, sign: +1, coords: [3.000683296895268, 8.085554755295208]}
  - {type: P, sign: +1, coords: [3.4426689927060616, 8.187215185454644]}
  - {type: P, sign: -1, coords: [5.688903623670482, 0.009816950320081064]}
  - {type: P, sign: -1, coords: [4.253568961410448, 5.218701050593699]}
  - {type: P, sign: -1, coords: [5.0494757288420775, 5.13025040028425]}
  - {type: P, sign: +1, coords: [4.582148656183763, 8.149366226898625]}
  - {type: T, sign: +1, coords: [9.359174568018863, 0.1500620468950965]}
  - {type: T, sign: +1, coords: [8.70598771847954, 5.730848182486651]}
  - {type: P, sign: +1, coords: [8.586341017451998, 9.482480846672608]}
  - {type: P, sign: +1, coords: [1.1192743072321454, 5.445897698517841]}
  - {type: P, sign: +1, coords: [6.748808927083899, 7.951221193640604]}
  - {type: P, sign: +1, coords: [1.016635559640736, 5.285129020651794]}
  - {type: T, sign: +1, coords: [0.24231067175411805, 5.645660427877864]}
  - {type: D, sign: -1, coords: [2.9673457228431728, 2.3671052011335494]}
  - {type: P, sign: -1, coords: [4.35018523499439, 2.1609863538817122]}
  - {type: P, sign: -1, coords: [0.6062886049134306, 1.7869261177771691]}
  - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
  - {type: P, sign: -1, coords: [7.04715457897144, 8.728839723721475]}
  - {type: D, sign: +1, coords: [3.2405134527846204, 3.4803437902647985]}
  - {type: D, sign: +1, coords: [6.742610075456865, 5.607561498385746]}
  - {type: T, sign: -1, coords: [4.480032335713521, 0.9979276729317662]}
  - {type: O, role: division, sign: +1, coords: [8.46136614304726, 6.200902878015814]}
  - {type: P, sign: -1, coords: [0.7604091175673255, 8.364812930108425]}
  - {type: I, role: morphogen2, sign: -1, coords: [3.9883479995593256, 6.457749738561666]}
  - {type: P, sign: -1, coords: [1.4214386437795665, 9.00891418509639]}
