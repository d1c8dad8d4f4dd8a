# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "32c4cc95f86456d9"
  generation: "250"
  fitness: "5.1339309321271243"
  seed: "2"
  evaluation_seed: "18427859950018902631"
  program: "animat 0.1.0 (commit f1fe7a2cff15, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-24T23:14:22Z"
elements:
  - {type: T, sign: -1, coords: [6.662063745020172, 0.7640142776938142]}
  - {type: D, sign: -1, coords: [8.010912299318417, 3.8635421975743176]}
  - {type: D, sign: +1, coords: [3.862452466693531, 5.976568582761715]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.614786940881776, 3.3371479448571346]}
  - {type: T, sign: +1, coords: [8.972258769498996, 1.2847733265103578]}
  - {type: D, sign: +1, coords: [3.8423556297104025, 3.5027486828761125]}
  - {type: P, sign: +1, coords: [5.377320689927152, 8.778842049064874]}
  - {type: T, sign: +1, coords: [4.827456119067597, 9.154495360789666]}
  - {type: P, sign: -1, coords: [0.5320312867636048, 4.753477335769857]}
  - {type: P, sign: +1, coords: [8.533418030362002, 7.780484182741022]}
  - {type: T, sign: -1, coords: [8.261105802819683, 4.981918631357235]}
  - {type: T, sign: +1, coords: [5.763933780117493, 1.9186571461304278]}
  - {type: I, role: bias, sign: -1, coords: [1.1592019333876662, 7.736832085692402]}
  - {type: D, sign: -1, coords: [2.445609393956174, 6.662564015014982]}
  - {type: D, sign: +1, coords: [6.1508873918028115, 1.2684654482029927]}
  - {type: P, sign: +1, coords: [3.343836685137488, 7.0961657247221135]}
  - {type: T, sign: +1, coords: [5.024114746635333, 2.9450056980279467]}
  - {type: O, role: rotate_right, sign: +1, coords: [2.264710631615958, 1.5667125420271943]}
  - {type: I, role: morphogen2, sign: +1, coords: [5.997176677574776, 0.9368636656701657]}
  - {type: D, sign: +1, coords: [0.24026435636897148, 6.307838333219998]}
  - {type: O, role: contraction, sign: +1, coords: [7.14469502933873, 4.939765055987492]}
  - {type: O, role: contraction, sign: +1, coords: [7.14469502933873, 4.939765055987492]}
  - {type: O, role: contraction, sign: -1, coords: [9.800544503010189, 3.2541173012341944]}
  - {type: I, role: food, sign: -1, coords: [5.27268622278749, 9.582756152184041]}
  - {type: O, role: contraction, sign: +1, coords: [6.896406191515007, 4.696537130734151]}
  - {type: O, role: contraction, sign: +1, coords: [9.365912735576904, 3.2519197983605936]}
  - {type: I, role: food, sign: -1, coords: [5.274857319186186, 9.113786244764796]}
  - {type: T, sign: +1, coords: [7.780413295079661, 3.547746198250381]}
  - {type: O, role: division, sign: +1, coords: [4.443501294040858, 4.286931259247025]}
  - {type: O, role: expansion, sign: +1, coords: [8.396833196027519, 5.239686884593293]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: P, sign: +1, coords: [0.663750502426439, 0.6377654195295501]}
  - {type: D, sign: +1, coords: [6.520808213728122, 3.8722636288616945]}
  - {type: P, sign: +1, coords: [4.425471858006411, 7.249580666581387]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.838779944554392, 3.2152633175452894]}
  - {type: D, sign: +1, coords: [2.5677994690147634, 4.105694801282493]}
  - {type: D, sign: +1, coords: [5.712985875646818, 6.191646950149519]}
  - {type: T, sign: +1, coords: [4.758582549440086, 8.175571670452367]}
  - {type: T, sign: +1, coords: [8.972258769498996, 1.2847733265103578]}
  - {type: P, sign: +1, coords: [0.27485575412558916, 4.565836719656388]}
  - {type: D, sign: -1, coords: [2.3899922982790636, 8.46710627550916]}
  - {type: P, sign: +1, coords: [6.732683441756061, 5.242791652292684]}
  - {type: P, sign: +1, coords: [4.680856046352636, 5.109541585478889]}
  - {type: T, sign: +1, coords: [8.777345169164265, 6.274632818847758]}
  - {type: P, sign: +1, coords: [5.614098543796705, 4.332150942621304]}
  - {type: P, sign: +1, coords: [8.914294319649844, 0.47407016648994327]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [1.3655943640625368, 1.3128998581051665]}
  - {type: T, sign: +1, coords: [0.19847688015836695, 8.338783606683986]}
  - {type: D, sign: +1, coords: [7.415859263904051, 8.937839213185207]}
  - {type: P, sign: +1, coords: [6.807630049581142, 3.9285883900962073]}
  - {type: T, sign: +1, coords: [6.9712532716209585, 2.4399721280800524]}
  - {type: D, sign: -1, coords: [9.650823946753528, 9.790856344474214]}
  - {type: T, sign: -1, coords: [3.845714964960606, 1.2728492316492417]}
  - {type: O, role: contraction, sign: +1, coords: [7.3631474849521545, 3.5615218905333537]}
  - {type: I, role: food, sign: -1, coords: [5.472955593045761, 9.149641352223911]}
  - {type: P, sign: +1, coords: [6.8656793957363345, 3.3515618567761614]}
  - {type: P, sign: -1, coords: [3.5046256194244996, 3.8684250189752922]}
  - {type: D, sign: +1, coords: [3.460436409001677, 3.423670319698736]}
  - {type: D, sign: +1, coords: [0.3415295719965139, 6.994912800114222]}
  - {type: D, sign: -1, coords: [3.073034936579199, 6.199234279379774]}
  - {type: T, sign: -1, coords: [3.126022704632718, 2.055852729845233]}
  - {type: O, role: contraction, sign: +1, coords: [6.728337693071078, 4.391225847314298]}
  - {type: P, sign: +1, coords: [9.794000537989369, 7.110361873560992]}
  - {type: D, sign: -1, coords: [3.8423556297104025, 3.5027486828761125]}
  - {type: D, sign: -1, coords: [5.377320689927152, 8.778842049064874]}
