# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "be0b602abb7a2bad"
  generation: "250"
  fitness: "15.557285921488614"
  seed: "6"
  evaluation_seed: "12180134563880973247"
  program: "animat 0.1.0 (commit cc4b290bd18c, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T03:15:29Z"
elements:
  - {type: O, role: contraction, sign: -1, coords: [6.427395568832146, 2.190072033461942]}
  - {type: P, sign: -1, coords: [4.727474044179555, 8.52558556116765]}
  - {type: I, role: food, sign: -1, coords: [3.9592532310513957, 6.073311217156566]}
  - {type: P, sign: +1, coords: [8.12898788523397, 0.10292223318907387]}
  - {type: O, role: division, sign: +1, coords: [9.510734174460664, 8.799143455506387]}
  - {type: T, sign: +1, coords: [8.5479662052189, 7.615493528021119]}
  - {type: D, sign: -1, coords: [1.656532255023458, 8.686643616943021]}
  - {type: P, sign: +1, coords: [0.8918060873784538, 7.48819171340041]}
  - {type: T, sign: +1, coords: [8.515992591546766, 7.417408143414189]}
  - {type: T, sign: -1, coords: [1.3746999796021258, 0.10515536650832269]}
  - {type: P, sign: +1, coords: [5.3799950706853235, 1.8010000478166959]}
  - {type: P, sign: +1, coords: [4.129610023859162, 7.804010161997699]}
  - {type: T, sign: -1, coords: [0.8896499553054108, 3.7924171125947517]}
  - {type: T, sign: +1, coords: [3.865830363333184, 4.945179365385146]}
  - {type: D, sign: +1, coords: [2.151703856712434, 7.738950891561119]}
  - {type: D, sign: -1, coords: [2.5908419888481213, 0.31393765322219735]}
  - {type: P, sign: -1, coords: [4.136577301654453, 4.484872033496656]}
  - {type: P, sign: -1, coords: [2.224628725348079, 4.778571760455282]}
  - {type: D, sign: +1, coords: [9.77121443446328, 8.63306239604331]}
  - {type: T, sign: +1, coords: [6.478594905881687, 9.198075909608884]}
  - {type: T, sign: -1, coords: [8.712287056401562, 2.6302458728223326]}
  - {type: T, sign: +1, coords: [7.761102451529131, 8.988401638260077]}
  - {type: T, sign: +1, coords: [9.713674114564341, 8.756368715959594]}
  - {type: T, sign: +1, coords: [9.512735974137914, 8.418963371310443]}
  - {type: O, role: contraction, sign: -1, coords: [7.0950903549013855, 2.342950445143309]}
  - {type: T, sign: -1, coords: [9.913258159811571, 8.685265939555615]}
  - {type: P, sign: +1, coords: [1.248773144151973, 0.4453963749427633]}
  - {type: P, sign: +1, coords: [7.52089945084062, 9.679153586231726]}
  - {type: D, sign: +1, coords: [0.01749099530478304, 8.124114352290519]}
  - {type: D, sign: +1, coords: [0.49000208720706195, 8.431670559887804]}
  - {type: D, sign: +1, coords: [0.8370339369293109, 7.86849917994]}
  - {type: P, sign: +1, coords: [8.69180348312142, 2.5550867798047006]}
  - {type: I, role: morphogen0, sign: +1, coords: [0.3733703348268206, 6.759100063674257]}
  - {type: O, role: contraction, sign: +1, coords: [5.477680020747896, 3.15137936730623]}
  - {type: P, sign: -1, coords: [4.727474044179555, 8.52558556116765]}
  - {type: P, sign: +1, coords: [9.56893033788367, 8.89558323187241]}
  - {type: T, sign: +1, coords: [3.53794961859184, 8.248252842170327]}
  - {type: P, sign: -1, coords: [6.657693275524046, 1.2835523468269274]}
  - {type: T, sign: -1, coords: [8.658168934725463, 6.9718327899662835]}
  - {type: P, sign: +1, coords: [7.4893039203699665, 0.6488516910313333]}
  - {type: P, sign: -1, coords: [2.3591072250085574, 0.09606748523467143]}
  - {type: P, sign: +1, coords: [3.5059466031046354, 3.0726062135333816]}
  - {type: P, sign: -1, coords: [2.6756872698803402, 0.131767602664592]}
  - {type: P, sign: +1, coords: [2.0289152885619544, 5.807738675228836]}
  - {type: T, sign: +1, coords: [1.1230508470853235, 6.836578804780111]}
  - {type: T, sign: -1, coords: [8.17631244419957, 5.1252595805044665]}
  - {type: D, sign: -1, coords: [1.656532255023458, 8.686643616943021]}
  - {type: P, sign: +1, coords: [4.129610023859162, 7.804010161997699]}
  - {type: P, sign: -1, coords: [0.259947047505353, 4.847955543427981]}
  - {type: T, sign: +1, coords: [4.8461057665984235, 3.810735860773603]}
  - {type: D, sign: +1, coords: [2.151703856712434, 7.738950891561119]}
  - {type: D, sign: -1, coords: [7.32043696114462, 1.2854310723528215]}
  - {type: T, sign: +1, coords: [2.356528143228767, 0.5042227427931234]}
  - {type: O, role: rotate_right, sign: -1, coords: [3.497844228744639, 8.516212012035615]}
  - {type: I, role: morphogen1, sign: +1, coords: [6.841755577133638, 1.7889949721120078]}
  - {type: I, role: bias, sign: -1, coords: [4.175697162739413, 6.113566068163752]}
  - {type: T, sign: -1, coords: [3.19623167625773, 6.420079273301683]}
  - {type: D, sign: +1, coords: [8.143903841923484, 0.31146943254177484]}
  - {type: T, sign: +1, coords: [4.117965572689404, 8.979629187968625]}
  - {type: D, sign: -1, coords: [4.149618889209456, 9.222359327513047]}
  - {type: I, role: morphogen2, sign: +1, coords: [9.684140002045924, 7.3519699159155705]}
  - {type: O, role: rotate_left, sign: +1, coords: [8.065173049551687, 1.2160179312668715]}
  - {type: O, role: expansion, sign: +1, coords: [1.4263627876954477, 8.568058386308486]}
  - {type: O, role: expansion, sign: +1, coords: [1.6136835593245356, 8.394797835027132]}
  - {type: P, sign: -1, coords: [4.275187572259536, 6.3963034573728015]}
  - {type: P, sign: -1, coords: [4.95617857565733, 5.014899114195193]}
  - {type: P, sign: -1, coords: [3.3049726700598803, 8.54736343149219]}
  - {type: T, sign: -1, coords: [6.071708203794328, 1.1655831457844679]}
  - {type: P, sign: -1, coords: [2.7862701568122783, 3.054924812715215]}
  - {type: I, role: morphogen1, sign: +1, coords: [6.6451490309359365, 1.5262128646047226]}
