# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "212e9f4fa2ddf05c"
  generation: "248"
  fitness: "12.728738902138417"
  seed: "1"
  evaluation_seed: "2703155178905512930"
  program: "animat 0.1.0 (commit 2daa45afe040)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T01:46:49Z"
elements:
  - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
  - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
  - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
  - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
  - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
  - {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}
  - {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
  - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
  - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
  - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
  - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
  - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
  - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
  - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
  - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
  - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
  - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
  - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
  - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
  - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
  - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
  - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
  - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
  - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
  - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
  - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
  - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
  - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
  - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
  - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
  - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
  - {type: O, role: expansion, sign: +1, coords: [9.377676776701332, 1.001842339426827]}
  - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
  - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
  - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
  - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
  - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
  - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
  - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
  - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
  - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
  - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
  - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
  - {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}
  - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
  - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
  - {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}
  - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
  - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
  - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
  - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
  - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
  - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
  - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
  - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
  - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
  - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
  - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
  - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
  - {type: T, sign: -1, coords: [7.903857941086974, 5.912708458599399]}
  - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
  - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
  - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
  - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
  - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
