# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "32c4cc95f86456d9"
  generation: "500"
  fitness: "11.512526168962916"
  seed: "2"
  evaluation_seed: "1139111155777729881"
  program: "animat 0.1.0 (commit cc4b290bd18c, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T03:45:48Z"
elements:
  - {type: P, sign: -1, coords: [5.45479241528232, 0.5360134629859449]}
  - {type: T, sign: -1, coords: [3.431428980365397, 6.587674559150965]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.614786940881776, 3.3371479448571346]}
  - {type: D, sign: +1, coords: [9.7952143141789, 1.1794414007962375]}
  - {type: D, sign: +1, coords: [2.9502443070379183, 4.31232304166964]}
  - {type: P, sign: +1, coords: [4.4995688001216685, 9.835087167269867]}
  - {type: T, sign: -1, coords: [4.97239841890442, 9.79604822330709]}
  - {type: O, role: expansion, sign: -1, coords: [9.614706293794583, 5.6788268155198764]}
  - {type: P, sign: -1, coords: [4.928940614871526, 9.826635576182383]}
  - {type: O, role: expansion, sign: -1, coords: [8.803599438207433, 5.961011095725661]}
  - {type: P, sign: -1, coords: [0.8793301178164241, 3.8178083858334677]}
  - {type: D, sign: -1, coords: [0.5320312867636048, 4.753477335769857]}
  - {type: P, sign: +1, coords: [8.533418030362002, 7.780484182741022]}
  - {type: T, sign: -1, coords: [8.261105802819683, 4.981918631357235]}
  - {type: T, sign: +1, coords: [6.742348877114603, 1.5857410710789903]}
  - {type: I, role: bias, sign: -1, coords: [1.1592019333876662, 7.736832085692402]}
  - {type: O, role: expansion, sign: -1, coords: [8.748561383792097, 6.018655952951141]}
  - {type: P, sign: +1, coords: [2.1275840276088833, 5.112839938026724]}
  - {type: P, sign: +1, coords: [6.111125129757424, 2.361140629634191]}
  - {type: P, sign: +1, coords: [3.877505406240308, 7.57713215419288]}
  - {type: O, role: rotate_right, sign: +1, coords: [2.3182191346030203, 0.6754508488524564]}
  - {type: O, role: expansion, sign: -1, coords: [8.95102440309725, 6.203538485720967]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: P, sign: +1, coords: [0.663750502426439, 0.6377654195295501]}
  - {type: I, role: morphogen2, sign: -1, coords: [6.688373817939111, 0.41611818531933126]}
  - {type: D, sign: +1, coords: [0.38189107738283273, 6.491168799966056]}
  - {type: O, role: contraction, sign: +1, coords: [7.007061794683266, 5.130132090078561]}
  - {type: O, role: contraction, sign: -1, coords: [5.561035949347074, 4.595733281404191]}
  - {type: O, role: expansion, sign: -1, coords: [8.95102440309725, 6.203538485720967]}
  - {type: O, role: contraction, sign: -1, coords: [9.687801941704437, 1.820235877780308]}
  - {type: I, role: food, sign: -1, coords: [4.694320008252321, 9.905747375106987]}
  - {type: D, sign: -1, coords: [9.611306870353348, 9.347324875345125]}
  - {type: O, role: contraction, sign: -1, coords: [8.751859830095192, 3.923001020913159]}
  - {type: P, sign: -1, coords: [8.114870259175042, 3.656569726694254]}
  - {type: D, sign: -1, coords: [4.504147102484888, 6.435026475367635]}
  - {type: O, role: contraction, sign: +1, coords: [9.048738308353327, 4.095242798718002]}
  - {type: T, sign: -1, coords: [7.631649214339303, 4.0525127526093305]}
  - {type: D, sign: -1, coords: [5.763933780117493, 1.9186571461304278]}
  - {type: O, role: expansion, sign: -1, coords: [8.95102440309725, 6.203538485720967]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: I, role: food, sign: -1, coords: [5.473147662913226, 9.40508183896343]}
  - {type: O, role: contraction, sign: +1, coords: [7.773036243640297, 4.3088227581079614]}
  - {type: O, role: division, sign: +1, coords: [4.621305730182745, 4.23165595068909]}
  - {type: P, sign: -1, coords: [8.239227491746691, 5.957196931106043]}
  - {type: P, sign: -1, coords: [5.763933780117493, 1.9186571461304278]}
  - {type: O, role: expansion, sign: -1, coords: [8.95102440309725, 6.203538485720967]}
  - {type: P, sign: +1, coords: [4.936125788941922, 9.810829490515296]}
  - {type: P, sign: +1, coords: [0.663750502426439, 0.6377654195295501]}
  - {type: D, sign: +1, coords: [6.520808213728122, 3.8722636288616945]}
  - {type: I, role: morphogen0, sign: +1, coords: [6.838779944554392, 3.2152633175452894]}
  - {type: T, sign: -1, coords: [6.291584325849182, 9.447948232012134]}
  - {type: D, sign: +1, coords: [1.283318486152486, 2.844910178226315]}
  - {type: T, sign: +1, coords: [1.944161073934508, 9.91897535743378]}
  - {type: D, sign: +1, coords: [1.765947784667849, 8.158127301007765]}
  - {type: P, sign: +1, coords: [6.732683441756061, 5.242791652292684]}
  - {type: P, sign: +1, coords: [4.680856046352636, 5.109541585478889]}
  - {type: T, sign: +1, coords: [8.777345169164265, 6.274632818847758]}
  - {type: P, sign: +1, coords: [5.614098543796705, 4.332150942621304]}
  - {type: P, sign: -1, coords: [8.737766927227497, 0.07565045463796727]}
  - {type: P, sign: -1, coords: [0.7636781976190476, 7.711986633308286]}
  - {type: D, sign: +1, coords: [1.3655943640625368, 1.3128998581051665]}
  - {type: T, sign: +1, coords: [0.7072629210831038, 8.422486725674501]}
  - {type: D, sign: +1, coords: [7.415859263904051, 8.937839213185207]}
  - {type: P, sign: +1, coords: [6.807630049581142, 3.9285883900962073]}
  - {type: T, sign: +1, coords: [6.675666258788726, 2.5194653216343044]}
  - {type: D, sign: +1, coords: [9.940078824416968, 9.288311025424532]}
  - {type: T, sign: -1, coords: [3.98508110975282, 1.4007074552590784]}
  - {type: O, role: contraction, sign: +1, coords: [7.6119940702349504, 2.993531589773616]}
  - {type: O, role: expansion, sign: -1, coords: [8.95102440309725, 6.203538485720967]}
  - {type: T, sign: +1, coords: [4.846071142279515, 9.680424183247245]}
  - {type: I, role: food, sign: -1, coords: [5.160489358581917, 8.90785948367026]}
  - {type: P, sign: +1, coords: [6.8656793957363345, 3.3515618567761614]}
  - {type: P, sign: -1, coords: [3.5046256194244996, 3.8684250189752922]}
  - {type: D, sign: +1, coords: [3.460436409001677, 3.423670319698736]}
  - {type: D, sign: +1, coords: [0.3415295719965139, 6.994912800114222]}
  - {type: D, sign: -1, coords: [3.0744817511074283, 7.310334997167129]}
  - {type: T, sign: -1, coords: [3.126022704632718, 2.055852729845233]}
  - {type: O, role: contraction, sign: +1, coords: [5.6540647120015795, 5.695094916294846]}
  - {type: P, sign: +1, coords: [9.794000537989369, 7.110361873560992]}
  - {type: D, sign: -1, coords: [3.8423556297104025, 3.5027486828761125]}
  - {type: D, sign: -1, coords: [5.377320689927152, 8.778842049064874]}
