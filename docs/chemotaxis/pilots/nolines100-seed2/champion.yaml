# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "1cffb7d6d27a0131"
  generation: "250"
  fitness: "3.3611167627620047"
  seed: "2"
  evaluation_seed: "18427859950018902631"
  program: "animat 0.1.0 (commit 4b52503095e4, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-24T22:40:30Z"
elements:
  - {type: P, sign: +1, coords: [7.746646000162352, 0.582146986316183]}
  - {type: T, sign: -1, coords: [3.8838436297980596, 8.128408555816023]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.614786940881776, 3.3371479448571346]}
  - {type: T, sign: -1, coords: [1.1811381199133177, 6.094764388243358]}
  - {type: T, sign: -1, coords: [4.510875534548477, 8.064417960303052]}
  - {type: P, sign: -1, coords: [8.719867614858499, 7.921371457078035]}
  - {type: T, sign: -1, coords: [8.410305076981569, 4.55422902830885]}
  - {type: T, sign: -1, coords: [6.892765355567726, 2.314871220855357]}
  - {type: I, role: bias, sign: -1, coords: [0.6809396814292391, 7.69296647615111]}
  - {type: T, sign: +1, coords: [4.311976568587056, 5.595216929140478]}
  - {type: T, sign: +1, coords: [6.150825289017161, 2.0217118905151508]}
  - {type: P, sign: +1, coords: [6.05207416826501, 1.894969806045954]}
  - {type: D, sign: +1, coords: [3.3413205771439576, 6.010284962776667]}
  - {type: O, role: rotate_right, sign: -1, coords: [2.264710631615958, 1.5667125420271943]}
  - {type: I, role: morphogen2, sign: +1, coords: [5.712662323642979, 1.9773231040407302]}
  - {type: O, role: division, sign: +1, coords: [5.45455133608267, 4.346788757446247]}
  - {type: O, role: expansion, sign: +1, coords: [8.492860394294192, 4.18638231457253]}
  - {type: P, sign: -1, coords: [4.341352739710975, 9.477362346318603]}
  - {type: O, role: expansion, sign: +1, coords: [8.492860394294192, 4.18638231457253]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: P, sign: +1, coords: [0.663750502426439, 0.6377654195295501]}
  - {type: D, sign: +1, coords: [6.520808213728122, 3.8722636288616945]}
  - {type: T, sign: +1, coords: [3.3066425724182626, 7.056220011562565]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.838779944554392, 3.2152633175452894]}
  - {type: D, sign: +1, coords: [4.209751297043586, 6.432655913190158]}
  - {type: T, sign: -1, coords: [5.087763978267579, 8.86064116918069]}
  - {type: T, sign: +1, coords: [9.886348372642356, 1.3456334728687296]}
  - {type: T, sign: -1, coords: [0.2767371717468876, 3.6155284499569444]}
  - {type: D, sign: +1, coords: [2.9413405596474442, 6.960038786940867]}
  - {type: P, sign: +1, coords: [6.5262444793737755, 5.2809850488297245]}
  - {type: P, sign: +1, coords: [6.2602583993290635, 5.032676826443615]}
  - {type: T, sign: +1, coords: [8.777345169164265, 6.274632818847758]}
  - {type: P, sign: +1, coords: [5.798279181570893, 4.300904524974611]}
  - {type: P, sign: +1, coords: [9.648477689840485, 1.6807556944873416]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [1.3655943640625368, 1.3128998581051665]}
  - {type: T, sign: +1, coords: [0.19847688015836695, 8.338783606683986]}
  - {type: D, sign: -1, coords: [7.93666309200664, 8.38222324155128]}
  - {type: P, sign: +1, coords: [6.786802210108912, 3.5191571655540193]}
  - {type: T, sign: +1, coords: [6.417755980842705, 2.3614064131393175]}
  - {type: T, sign: -1, coords: [8.86500571370483, 9.994944420261684]}
  - {type: T, sign: -1, coords: [3.9829940827594568, 1.742505390756247]}
  - {type: O, role: contraction, sign: +1, coords: [7.46531867147511, 4.517434679776201]}
  - {type: D, sign: +1, coords: [5.508358659208963, 2.761041838667694]}
  - {type: D, sign: +1, coords: [5.508358659208963, 2.761041838667694]}
  - {type: I, role: food, sign: +1, coords: [4.42841088224182, 9.148462923288672]}
  - {type: P, sign: +1, coords: [6.352381182024052, 3.258223508762259]}
  - {type: T, sign: +1, coords: [3.2729750596439784, 3.447740515929089]}
  - {type: T, sign: +1, coords: [3.3055276239858724, 3.5966146236671515]}
  - {type: D, sign: +1, coords: [0.3415295719965139, 6.994912800114222]}
  - {type: D, sign: -1, coords: [3.2545505956912897, 6.237463343216237]}
  - {type: T, sign: -1, coords: [3.9829940827594568, 1.742505390756247]}
  - {type: T, sign: -1, coords: [8.410305076981569, 4.55422902830885]}
  - {type: O, role: contraction, sign: +1, coords: [7.46531867147511, 4.517434679776201]}
  - {type: P, sign: +1, coords: [9.794000537989369, 7.110361873560992]}
  - {type: D, sign: -1, coords: [3.8423556297104025, 3.5027486828761125]}
  - {type: D, sign: -1, coords: [4.761020404800872, 8.771328947346205]}
