# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "749ed3f1cdf0fad0"
  generation: "99"
  fitness: "3.3791864487587495"
  seed: "5"
  evaluation_seed: "12281867646751361959"
  program: "animat 0.1.0 (commit cc4b290bd18c, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T03:43:12Z"
elements:
  - {type: P, sign: +1, coords: [6.182727849168554, 7.31041447003786]}
  - {type: P, sign: -1, coords: [2.894026086248317, 7.626400916578359]}
  - {type: T, sign: -1, coords: [4.367604701443588, 4.109614941931762]}
  - {type: T, sign: +1, coords: [8.846103679825696, 4.279085799852241]}
  - {type: I, role: food, sign: +1, coords: [7.9895848580926945, 6.47796585475353]}
  - {type: P, sign: -1, coords: [7.4288236061711075, 8.764153806999062]}
  - {type: P, sign: -1, coords: [4.760209728194696, 8.452505764987608]}
  - {type: P, sign: +1, coords: [6.98068013956362, 1.2742622929692415]}
  - {type: P, sign: +1, coords: [0.3182334018971485, 3.394662693690209]}
  - {type: T, sign: +1, coords: [2.5915512332099344, 4.464880967478014]}
  - {type: P, sign: +1, coords: [6.715416752433638, 7.578208169108118]}
  - {type: P, sign: -1, coords: [2.9496119510441554, 7.481676716730626]}
  - {type: T, sign: -1, coords: [4.367604701443588, 4.109614941931762]}
  - {type: T, sign: +1, coords: [8.943980877424412, 6.2331541830012815]}
  - {type: D, sign: +1, coords: [5.557859987827705, 8.626114452756067]}
  - {type: P, sign: +1, coords: [1.4325874747231448, 6.617806071458922]}
  - {type: P, sign: +1, coords: [5.30447163879152, 0.7070426541760959]}
  - {type: P, sign: +1, coords: [1.125307342509021, 0.6741832781963875]}
  - {type: T, sign: -1, coords: [1.5357064917809065, 6.650087202549146]}
  - {type: I, role: morphogen1, sign: -1, coords: [4.844683448287859, 1.2571091755509176]}
  - {type: D, sign: -1, coords: [9.297515007932121, 3.5494317301836125]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: D, sign: -1, coords: [1.4140576178327957, 7.123078117658942]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: P, sign: -1, coords: [6.439866909959786, 5.891910675813756]}
  - {type: D, sign: -1, coords: [6.931915295009835, 7.576264207561082]}
  - {type: D, sign: -1, coords: [9.297515007932121, 3.5494317301836125]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: D, sign: -1, coords: [1.4140576178327957, 7.123078117658942]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: P, sign: -1, coords: [3.6741821176805645, 6.925628785389901]}
  - {type: T, sign: -1, coords: [4.091176961175237, 3.5791409420918368]}
  - {type: T, sign: +1, coords: [8.846103679825696, 4.279085799852241]}
  - {type: P, sign: +1, coords: [1.7832030391378306, 5.122022426327766]}
  - {type: I, role: morphogen2, sign: -1, coords: [0.9636816762438927, 9.024774305811622]}
  - {type: I, role: morphogen2, sign: -1, coords: [0.9636816762438927, 9.024774305811622]}
  - {type: O, role: expansion, sign: -1, coords: [0.48025789401692887, 9.50705335252045]}
  - {type: P, sign: -1, coords: [9.911103826337266, 5.5725790531842865]}
  - {type: P, sign: -1, coords: [4.463259416077952, 1.7193261935668158]}
  - {type: P, sign: -1, coords: [5.678541408595418, 3.7562227653915037]}
  - {type: T, sign: -1, coords: [1.8830089190433363, 6.171211007764979]}
  - {type: I, role: morphogen1, sign: -1, coords: [4.773456320812328, 0.3249638898781296]}
  - {type: D, sign: -1, coords: [3.0448543125267387, 0.10171164377658681]}
  - {type: O, role: contraction, sign: -1, coords: [4.372973678673662, 3.6394350902690604]}
  - {type: P, sign: -1, coords: [8.567989374006352, 0.8950138893478307]}
  - {type: T, sign: -1, coords: [1.6243956216363153, 5.875752992964543]}
  - {type: P, sign: +1, coords: [5.092280992072955, 7.1418798639798595]}
  - {type: D, sign: +1, coords: [1.4140576178327957, 7.123078117658942]}
  - {type: D, sign: +1, coords: [7.8208488468058315, 1.353055363932456]}
  - {type: O, role: division, sign: +1, coords: [7.957009971471889, 1.9017029712288467]}
  - {type: T, sign: -1, coords: [1.4799026441279495, 1.9319884715666455]}
  - {type: P, sign: +1, coords: [3.0917662487363704, 0.32924129277369185]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: P, sign: -1, coords: [6.439866909959786, 5.891910675813756]}
  - {type: D, sign: -1, coords: [8.510608404168627, 5.229990886693909]}
  - {type: I, role: bias, sign: +1, coords: [6.3825387670836875, 7.792535460363535]}
  - {type: O, role: contraction, sign: -1, coords: [3.840507892695908, 3.378078583980653]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: O, role: contraction, sign: -1, coords: [3.930330795111593, 4.010022107424831]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: O, role: contraction, sign: -1, coords: [3.795534381751603, 3.5420174284763193]}
  - {type: T, sign: -1, coords: [9.726355822152328, 2.8668243444143986]}
  - {type: D, sign: +1, coords: [9.141881177300037, 2.7985541776512557]}
  - {type: O, role: contraction, sign: -1, coords: [4.291100694452567, 4.188004111199308]}
  - {type: T, sign: -1, coords: [7.238298430788749, 8.278479201426402]}
