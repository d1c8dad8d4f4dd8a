# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "dbffb9b9182678ac"
  generation: "250"
  fitness: "7.0008977663624377"
  seed: "8"
  evaluation_seed: "10203064482754906329"
  program: "animat 0.1.0 (commit 4b6a42173485)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-22T07:42:52Z"
elements:
  - {type: O, role: rotate_left, sign: -1, coords: [9.53768615940644, 6.933415780094437]}
  - {type: I, role: morphogen2, sign: +1, coords: [6.875244745752772, 2.4487117604783]}
  - {type: O, role: contraction, sign: +1, coords: [3.46499542123582, 0.5812905523334273]}
  - {type: O, role: expansion, sign: -1, coords: [6.143836502999594, 0.6822861521938859]}
  - {type: T, sign: -1, coords: [2.0367375265280825, 1.9568228518414763]}
  - {type: D, sign: -1, coords: [3.632548316200725, 1.127320265658899]}
  - {type: P, sign: +1, coords: [4.302494060090008, 8.518237805074614]}
  - {type: T, sign: +1, coords: [8.93876713249186, 7.836319737605489]}
  - {type: T, sign: +1, coords: [2.007656683009742, 1.6581961412595192]}
  - {type: T, sign: +1, coords: [4.648696139308019, 2.037447125251362]}
  - {type: P, sign: +1, coords: [9.406995711702734, 7.949578417387454]}
  - {type: D, sign: +1, coords: [9.73057169290065, 1.7757353155931614]}
  - {type: T, sign: +1, coords: [1.0891255016731738, 3.4991693417397483]}
  - {type: T, sign: -1, coords: [2.0367375265280825, 1.9568228518414763]}
  - {type: D, sign: -1, coords: [3.632548316200725, 1.127320265658899]}
  - {type: P, sign: +1, coords: [9.75826276527546, 4.396303676335388]}
  - {type: P, sign: -1, coords: [1.506562518198635, 3.5676108503129464]}
  - {type: P, sign: +1, coords: [2.780134402791205, 2.6636733998604303]}
  - {type: T, sign: +1, coords: [0.296700676402294, 8.270878212418333]}
  - {type: T, sign: +1, coords: [9.687330366268572, 3.2212669264366522]}
  - {type: D, sign: -1, coords: [2.5088472207403614, 6.542098460376056]}
  - {type: O, role: division, sign: -1, coords: [5.424767611434085, 1.8799482440704078]}
  - {type: O, role: contraction, sign: +1, coords: [3.451123080989638, 2.4977400638104124]}
  - {type: O, role: contraction, sign: +1, coords: [1.7306359058733634, 1.851613696562715]}
  - {type: O, role: contraction, sign: +1, coords: [1.7306359058733634, 1.851613696562715]}
  - {type: D, sign: +1, coords: [9.73057169290065, 1.7757353155931614]}
  - {type: D, sign: +1, coords: [1.0891255016731738, 3.4991693417397483]}
  - {type: T, sign: -1, coords: [2.0367375265280825, 1.9568228518414763]}
  - {type: O, role: contraction, sign: +1, coords: [2.05809333769339, 1.2160229246356324]}
  - {type: I, role: morphogen0, sign: +1, coords: [9.836073619568616, 4.951058139935283]}
  - {type: O, role: expansion, sign: -1, coords: [6.21025689859587, 1.7403316346352815]}
  - {type: T, sign: -1, coords: [0.5562507559436701, 7.389568938913213]}
  - {type: P, sign: +1, coords: [8.03195880994675, 2.5766152959108437]}
  - {type: T, sign: +1, coords: [0.3641373702191852, 7.143241301126123]}
  - {type: P, sign: -1, coords: [7.997417778931597, 2.2216115162331507]}
  - {type: P, sign: +1, coords: [7.637569800788954, 9.308844714260605]}
  - {type: D, sign: -1, coords: [9.91264961133377, 8.957415273645962]}
  - {type: O, role: rotate_right, sign: -1, coords: [0.058043176433034915, 4.515347173872183]}
  - {type: O, role: rotate_right, sign: -1, coords: [2.2398602056029557, 4.047322998551371]}
  - {type: I, role: bias, sign: +1, coords: [4.265486037836852, 8.747384493022915]}
  - {type: D, sign: +1, coords: [0.5154032289620545, 7.235020472767725]}
  - {type: D, sign: -1, coords: [6.499743865771088, 6.99737562521493]}
  - {type: P, sign: -1, coords: [0.7618072970714806, 8.394040130861425]}
  - {type: P, sign: +1, coords: [9.488634145905007, 5.772881340465024]}
  - {type: T, sign: +1, coords: [9.224116254029234, 4.064315824071637]}
  - {type: T, sign: -1, coords: [3.685727246114317, 1.0806601130749371]}
  - {type: T, sign: -1, coords: [2.49693348379699, 1.174644048411451]}
  - {type: D, sign: -1, coords: [6.333381373029506, 3.183187212303493]}
  - {type: P, sign: +1, coords: [7.637569800788954, 9.308844714260605]}
  - {type: P, sign: +1, coords: [9.201648210182233, 3.85181339729409]}
  - {type: T, sign: -1, coords: [7.7218394286333805, 6.007029129204763]}
  - {type: P, sign: -1, coords: [7.606076843831852, 2.7799149163181984]}
  - {type: P, sign: -1, coords: [8.71476104436994, 8.340821752893788]}
  - {type: O, role: expansion, sign: -1, coords: [5.282208464837688, 1.2327973164366024]}
  - {type: O, role: expansion, sign: -1, coords: [4.822000167375934, 0.8162851397719036]}
  - {type: T, sign: +1, coords: [9.645130726065116, 8.083566898357164]}
  - {type: O, role: expansion, sign: -1, coords: [4.482454080638721, 0.3761789700938908]}
  - {type: O, role: expansion, sign: -1, coords: [4.188352580793241, 0.7809143560380987]}
  - {type: I, role: food, sign: -1, coords: [1.3169613617932785, 7.768867429232314]}
  - {type: P, sign: -1, coords: [0.5798893936934745, 8.580069423976306]}
  - {type: D, sign: +1, coords: [8.90668312411716, 3.3616704605089645]}
  - {type: P, sign: +1, coords: [0.21299368290787934, 3.2397691798976016]}
  - {type: P, sign: +1, coords: [7.902161238695438, 0.37973394268633165]}
  - {type: D, sign: +1, coords: [6.622344295374937, 8.968575814219491]}
  - {type: P, sign: -1, coords: [6.918767904596963, 9.87024872470549]}
  - {type: P, sign: +1, coords: [5.30555802160258, 4.269260405743528]}
  - {type: T, sign: +1, coords: [0.1710152704852419, 5.3249101809301065]}
  - {type: I, role: morphogen1, sign: +1, coords: [9.272333599186192, 6.228767380256499]}
