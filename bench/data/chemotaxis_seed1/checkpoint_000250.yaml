# animat checkpoint: the whole state of an evolution run after a generation
format: animat-checkpoint
version: 3
experiment_hash: "6ab27becbedcbd56"
generation: 250
seed_trial: 1179
finished: true
stop_reason: "reached ga.max_generations = 250"
champion_generation: 248
champion:
  fitness: 12.728738902138417
  viable: true
  reason: ""
  displacement: 70.33027844025426
  remaining: [0, 0, 0, 0]
  food_steps: [6431, 12054, 4708, 9349]
  cells: 12
  simulated_steps: 35142
  eval_seed: 2703155178905512930
  genome: |
    # animat genome: one element a line (types P T D I O)
    format: animat-genome
    version: 1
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
population:
  - fitness: 12.728738902138417
    viable: true
    reason: ""
    displacement: 70.33027844025426
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12054, 4708, 9349]
    cells: 12
    simulated_steps: 35142
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
  - fitness: 12.728738902138417
    viable: true
    reason: ""
    displacement: 70.33027844025426
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12054, 4708, 9349]
    cells: 12
    simulated_steps: 35142
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.647898116882754
    viable: true
    reason: ""
    displacement: 69.67490584413778
    remaining: [0, 0, 0, 0]
    food_steps: [6430, 12195, 4708, 9463]
    cells: 12
    simulated_steps: 35396
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.594041299446761, 9.91560091583592]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.806530148401956, 4.676922787276388]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [8.5862149147751, 4.553928058856978]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.728738902138417
    viable: true
    reason: ""
    displacement: 70.33027844025426
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12054, 4708, 9349]
    cells: 12
    simulated_steps: 35142
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [1.7901882461757008, 2.682496445212284]}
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
        - {type: D, sign: -1, coords: [5.352142711192433, 0.7991071551716111]}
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
  - fitness: 1.8290430078103
    viable: true
    reason: ""
    displacement: 14.667987182635603
    remaining: [203.8913820857748, 298.7693414656755, 153.59692617379164, 329.46904461172295]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: -1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [6.742557377581112, 4.059235674073273]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [9.118207850102833, 0.4715383850382635]}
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
        - {type: P, sign: -1, coords: [3.385338001254914, 0.4259160282765936]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.512997324574306, 1.2723498387164878]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.1286541001605546
    viable: true
    reason: ""
    displacement: 20.368315058838036
    remaining: [229.27194070075615, 238.20257605704177, 210.30643073185462, 233.7039329168299]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.28553107331711, 9.843396689877293]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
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
        - {type: T, sign: +1, coords: [8.505308724630527, 7.394357452838784]}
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
        - {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.002827768245985
    viable: true
    reason: ""
    displacement: 36.81591191852988
    remaining: [218.01426423539718, 339.09866241069335, 178.3511458518271, 357.9321155519273]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
        - {type: I, role: bias, sign: -1, coords: [2.5609359620446632, 3.6646214323339423]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: O, role: contraction, sign: -1, coords: [7.7904167286815955, 5.211204672867671]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.728738902138417
    viable: true
    reason: ""
    displacement: 70.33027844025426
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12054, 4708, 9349]
    cells: 12
    simulated_steps: 35142
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
  - fitness: 1.421155914159972
    viable: true
    reason: ""
    displacement: 33.365288047649805
    remaining: [296.23615336166193, 398.500003830086, 225.79765925459492, 377.92612227086687]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: +1, coords: [9.935296515247598, 2.031462759316049]}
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
        - {type: T, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: D, sign: +1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: D, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [2.5631755323866963, 9.791511952361954]}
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
  - fitness: 0.930465310828805
    viable: true
    reason: ""
    displacement: 17.305104362924492
    remaining: [299.21030811277063, 393.41551047344035, 259.4823685194608, 414.14652346620215]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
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
        - {type: T, sign: -1, coords: [7.687573227442531, 5.728087435080046]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [6.360812784502961, 1.414283579201653]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.0975446074937683
    viable: true
    reason: ""
    displacement: 9.42982584066491
    remaining: [297.28071034048395, 443.1400469811782, 168.53036845896844, 327.46963794718135]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2764870054840824, 2.4215874338273666]}
        - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
        - {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}
        - {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: D, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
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
        - {type: T, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: -1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: -1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.290020498543669, 1.1745379602223613]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: -1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: +1, coords: [8.10100719150433, 5.713483114746305]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.4127478383523884
    viable: true
    reason: ""
    displacement: 11.846574595933607
    remaining: [244.8298431586754, 365.80654186982497, 172.60856305363092, 346.42851334438217]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.476111729287457, 9.7417150640974]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.3833354404665092, 2.1433864020789373]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: -1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: D, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.610504022817935
    viable: true
    reason: ""
    displacement: 69.47186780756347
    remaining: [0, 0, 0, 0]
    food_steps: [6515, 12268, 4723, 9415]
    cells: 12
    simulated_steps: 35521
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: +1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: D, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.815556808311125, 4.691444579896871]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [4.06460799361485, 7.593063287046402]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.81590957700179
    viable: true
    reason: ""
    displacement: 43.193737194070486
    remaining: [216.3884816510344, 365.5135761000031, 212.13699697343745, 425.14701202737297]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: +1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
        - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
        - {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}
        - {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [2.612212577436012, 2.5063507597526637]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.873720995651837, 8.687077776407703]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.7034514210578435, 0.6752785750581299]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [5.275201584832403, 9.311070289494623]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [7.083012254398847, 9.1515047948395]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 4.021470589844192
    viable: true
    reason: ""
    displacement: 47.97616820586649
    remaining: [0, 216.204328290963, 311.7668457697308, 345.0632689818946]
    food_steps: [10333, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 57933
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.476111729287457, 9.7417150640974]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.3833354404665092, 2.1433864020789373]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.154496174113527, 0.12308015307212727]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: +1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: D, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.499445036841731, 1.1822064769003038]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.8005637202045017
    viable: true
    reason: ""
    displacement: 13.85807290675535
    remaining: [210.68126236352552, 356.8516560945791, 108.28268205672099, 314.8234946574165]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.865200340967249, 1.8504262404114435]}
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
        - {type: T, sign: -1, coords: [6.181016610017176, 8.653026647375391]}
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
        - {type: T, sign: +1, coords: [9.624442945208381, 9.447225980134913]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.377676776701332, 1.001842339426827]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.299830031862894, 5.630250850397573]}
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
  - fitness: 2.7303772530114254
    viable: true
    reason: ""
    displacement: 59.92684444167782
    remaining: [189.81956341376522, 398.2777150458418, 141.95959830508727, 257.2069775641582]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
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
  - fitness: 12.723662957581062
    viable: true
    reason: ""
    displacement: 70.22314787905312
    remaining: [0, 0, 0, 0]
    food_steps: [6434, 12057, 4710, 9352]
    cells: 12
    simulated_steps: 35153
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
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
        - {type: P, sign: -1, coords: [9.004332212014509, 9.583525499405127]}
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
        - {type: T, sign: -1, coords: [3.6091533429244396, 1.7994409086648133]}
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
        - {type: O, role: rotate_left, sign: +1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 6.601490611276703
    viable: true
    reason: ""
    displacement: 62.588628471463345
    remaining: [0, 453.83706388019533, 0, 160.72905271416317]
    food_steps: [10998, 15000, 8179, 15000]
    cells: 12
    simulated_steps: 51777
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: +1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [1.8355353688921336, 1.950800798966033]}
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
        - {type: T, sign: -1, coords: [9.985396638979294, 0.8423262436949384]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: D, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.0568173460948547, 7.102543536794267]}
        - {type: T, sign: -1, coords: [8.640107536864829, 4.557726268520959]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [9.249961795662625, 0.6395577824345153]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.931309920294284, 0.2894031003333062]}
        - {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: D, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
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
        - {type: T, sign: -1, coords: [8.640107536864829, 4.557726268520959]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 9.672667103402539
    viable: true
    reason: ""
    displacement: 30.345755445983308
    remaining: [0, 133.16586887351755, 0, 0]
    food_steps: [7589, 15000, 5583, 11583]
    cells: 12
    simulated_steps: 42355
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: T, sign: +1, coords: [9.39066850258019, 9.688585651909467]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.207201779338909, 5.156322177206203]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.8590107541873406
    viable: true
    reason: ""
    displacement: 23.44636632389763
    remaining: [0, 185.6922726337056, 355.3185591857043, 525.2491304301683]
    food_steps: [11041, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 58641
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: +1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.96074229241225, 5.883661392225059]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [0.6792800657153997, 2.0910664329177275]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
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
        - {type: P, sign: -1, coords: [6.9848604033984625, 7.909043637313016]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: -1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 0.9277742932426511
    viable: true
    reason: ""
    displacement: 13.857647895607602
    remaining: [287.98089286889854, 412.86099238487003, 227.37875520967404, 411.5308254043577]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: +1, coords: [2.82832790355016, 7.229007120583541]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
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
        - {type: D, sign: +1, coords: [3.6088328576641304, 7.108146427146154]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.6595151294262593
    viable: true
    reason: ""
    displacement: 37.70590858753572
    remaining: [278.3885751334564, 432.01911535924944, 192.79018794397024, 334.64333849310594]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [0.6622109355659344, 2.3984495601776334]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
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
        - {type: P, sign: +1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
        - {type: D, sign: +1, coords: [9.14980337457543, 7.27607629164744]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
        - {type: T, sign: -1, coords: [0.7299636409660107, 5.377897057144606]}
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
  - fitness: 12.679799888403334
    viable: true
    reason: ""
    displacement: 69.72332775350014
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9400]
    cells: 12
    simulated_steps: 35280
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [0.41198788334426917, 1.7032895406398045]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.4344064452348064, 0.8125960034597508]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.5891852843360312, 1.0480844326940697]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: P, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.529034185416879
    viable: true
    reason: ""
    displacement: 28.775286591984134
    remaining: [250.2934286747542, 415.12712389558874, 217.9755943467932, 335.19247165198533]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: +1, coords: [9.110834606989437, 9.559755340909591]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [3.618714740348353, 0.11036994155786953]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 11.620967369218699
    viable: true
    reason: ""
    displacement: 65.62170179426835
    remaining: [0, 0, 0, 0]
    food_steps: [7245, 13333, 5313, 10452]
    cells: 12
    simulated_steps: 38943
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
        - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
        - {type: O, role: contraction, sign: -1, coords: [7.353486981131288, 5.310307975286353]}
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
        - {type: P, sign: +1, coords: [2.5112168195032933, 0.8527779030367263]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: -1, coords: [9.377676776701332, 1.001842339426827]}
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
        - {type: T, sign: +1, coords: [0.047640281241004945, 5.5842234316115436]}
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
        - {type: T, sign: -1, coords: [6.986927239992916, 6.027781098583413]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.973240640398171, 0.945247330880872]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 0.6707761206381065
    viable: true
    reason: ""
    displacement: 2.808477983868395
    remaining: [296.9217217221106, 437.49737613115076, 210.29794269561555, 409.44033506682763]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [5.376234165687076, 8.183217471081726]}
        - {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: P, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.4100585481380286
    viable: true
    reason: ""
    displacement: 12.025068331525667
    remaining: [216.5994801514644, 369.71184367973495, 173.32687913540232, 372.5389244303922]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [1.8355353688921336, 1.950800798966033]}
        - {type: O, role: contraction, sign: -1, coords: [7.7768044644224865, 4.083009585736091]}
        - {type: T, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: -1, coords: [8.641926494069812, 9.661727972378248]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: D, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: +1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.993286924099805, 0.6524953894804293]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.4235650149013417, 1.9553898445250495]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.1016281264765988, 5.405615353076925]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.3969215669947554
    viable: true
    reason: ""
    displacement: 31.690801346633634
    remaining: [293.41014374276756, 395.60945037615244, 226.22113530042537, 379.5170545558216]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2764870054840824, 2.4215874338273666]}
        - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
        - {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}
        - {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: D, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: -1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: -1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: -1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: +1, coords: [8.10100719150433, 5.713483114746305]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 11.748384074925577
    viable: true
    reason: ""
    displacement: 66.09920374627887
    remaining: [0, 0, 0, 0]
    food_steps: [7009, 13485, 5187, 10220]
    cells: 12
    simulated_steps: 38501
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: P, sign: +1, coords: [2.993286924099805, 0.6524953894804293]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.4235650149013417, 1.9553898445250495]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [8.232400454067816, 5.097266605902332]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.1016281264765988, 5.405615353076925]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.2530323238689893
    viable: true
    reason: ""
    displacement: 1.481986911542423
    remaining: [243.03607211186014, 361.6039824524036, 167.25567076737124, 338.74724041310867]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [1.817665158112022, 2.9657616893474987]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: +1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [6.649438122675443, 6.070771078611847]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [8.369350926525172, 4.905817050392247]}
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
        - {type: P, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: -1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [2.268331218187367, 9.396542567893068]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.8160639033238715
    viable: true
    reason: ""
    displacement: 45.58875550709685
    remaining: [208.47554075919254, 455.8985503464023, 40.81110938083804, 133.0992822407933]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: P, sign: +1, coords: [2.1438128427585124, 5.201234623271155]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
        - {type: D, sign: +1, coords: [9.14980337457543, 7.27607629164744]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.6021523628984213
    viable: true
    reason: ""
    displacement: 22.627620285350506
    remaining: [133.7601573991959, 299.7106163126547, 72.54432591194987, 234.144917499635]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.96074229241225, 5.883661392225059]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [0.6792800657153997, 2.0910664329177275]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.8756769600692405, 5.462248624658467]}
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
        - {type: O, role: contraction, sign: +1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: T, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: -1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 11.962878839690188
    viable: true
    reason: ""
    displacement: 67.29060865117607
    remaining: [0, 0, 0, 0]
    food_steps: [6896, 13226, 5066, 9998]
    cells: 12
    simulated_steps: 37786
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [8.263577860098763, 5.022982983001163]}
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
        - {type: P, sign: -1, coords: [9.371027702237214, 5.45757112489159]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.22211244687228415, 2.0106256600282366]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: +1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [0.9420327092290348, 2.1117320163442206]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [6.021892038439184, 2.0816284389316095]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.809530382360842
    viable: true
    reason: ""
    displacement: 27.98035769559574
    remaining: [106.84264678636441, 203.6470918851369, 324.0535273383534, 465.4874426105744]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: T, sign: +1, coords: [5.589999280071132, 5.11233305986275]}
        - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: P, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: T, sign: +1, coords: [8.472623450503319, 7.009741004974844]}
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
        - {type: T, sign: -1, coords: [7.839122050971433, 5.076926630586269]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.3761584123146893
    viable: true
    reason: ""
    displacement: 53.193760143143464
    remaining: [272.7486664684655, 384.66463062067714, 135.50715842814276, 282.16626070198646]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.870084278634979, 1.0477780833173345]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: T, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [0.59171833135663, 1.5648497228592204]}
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
        - {type: T, sign: -1, coords: [5.795839961436193, 9.139049035307984]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.2143458498812483
    viable: true
    reason: ""
    displacement: 0.4662835626546422
    remaining: [244.79926007610138, 374.81696817070616, 150.3243506723319, 348.05134962959846]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}
        - {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}
        - {type: O, role: contraction, sign: -1, coords: [7.550238092739512, 5.020960768126813]}
        - {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.6141369632179545, 4.645469954065113]}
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
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
        - {type: T, sign: +1, coords: [9.073187308730539, 6.190471536392465]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.79860354211417, 6.209242794486017]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.1898396632376236
    viable: true
    reason: ""
    displacement: 49.98966668865406
    remaining: [362.01785287088427, 369.1295043586955, 194.62318841914677, 198.21092256545643]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.19983579678902524, 2.9702311633498053]}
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
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: T, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [7.904099902692626, 0.03674513137073987]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: D, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.863061733660444, 1.7915924820125302]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.3407937390275513, 0.46640083363520946]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 9.967054719928795
    viable: true
    reason: ""
    displacement: 68.32410755948455
    remaining: [0, 81.37097250435802, 0, 0]
    food_steps: [8362, 15000, 6241, 12382]
    cells: 12
    simulated_steps: 44585
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: -1, coords: [1.3340068758143642, 3.1322863122355855]}
        - {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}
        - {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [6.6998916193466505, 3.9612373233553395]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.371027702237214, 5.45757112489159]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: +1, coords: [1.2024375956260593, 1.1008586249313566]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [8.174336242880061, 4.831180272743079]}
        - {type: D, sign: -1, coords: [0.22211244687228415, 2.0106256600282366]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: +1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.824348185961501, 9.124259093090874]}
        - {type: P, sign: +1, coords: [0.32073397419284494, 6.529522604732121]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.705121346299862, 4.680278839929425]}
        - {type: T, sign: +1, coords: [0.9420327092290348, 2.1117320163442206]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.1212210061673273
    viable: true
    reason: ""
    displacement: 6.858759500149328
    remaining: [294.6862258158565, 375.3462693218535, 224.0778462674248, 312.2713321291289]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.929271606885411, 5.271546841685945]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: P, sign: -1, coords: [1.6413364138271818, 3.4338502303431526]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: -1, coords: [6.820239283353865, 7.242625880565005]}
        - {type: T, sign: -1, coords: [0.7299636409660107, 5.377897057144606]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.771286385658637, 1.6496501707709055]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [4.086078917943485, 0.1588610055196354]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.7802625769069462
    viable: true
    reason: ""
    displacement: 1.732013126982129
    remaining: [177.4728898503679, 335.55208464613673, 81.49718508686074, 307.2289146697131]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.651025063255412, 0.683275433524674]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.947461433618553, 0.1123205918321023]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.76000944225986, 0.9139056343932681]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.482609362124244, 9.023907657315874]}
        - {type: D, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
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
  - fitness: 2.070398842497705
    viable: true
    reason: ""
    displacement: 17.181418212489362
    remaining: [179.48427058981386, 290.9258067099094, 121.53531121057999, 317.34642019052967]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: D, sign: -1, coords: [6.516571360937506, 6.951352680165848]}
        - {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}
        - {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [5.816578979938377, 5.3200611303303385]}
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
        - {type: T, sign: +1, coords: [9.083170467709667, 9.669576856901577]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.377676776701332, 1.001842339426827]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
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
        - {type: T, sign: -1, coords: [6.905848326258987, 6.018991234461709]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.371027702237214, 5.45757112489159]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.22211244687228415, 2.0106256600282366]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: +1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.7575621453957857, 5.771503251803056]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.4913825631668427, 2.3724140635814566]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [0.9420327092290348, 2.1117320163442206]}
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
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: P, sign: -1, coords: [9.202768387553592, 9.238880840321855]}
        - {type: P, sign: +1, coords: [2.993286924099805, 0.6524953894804293]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.4235650149013417, 1.9553898445250495]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: -1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.1016281264765988, 5.405615353076925]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 11.943535782082138
    viable: true
    reason: ""
    displacement: 69.00345577077356
    remaining: [0, 0, 0, 0]
    food_steps: [6524, 14165, 4773, 9925]
    cells: 12
    simulated_steps: 37987
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: D, sign: +1, coords: [2.5133932422044998, 2.7200534356404233]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: T, sign: +1, coords: [8.779982959620659, 5.841278247395528]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.7034514210578435, 0.6752785750581299]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [7.083012254398847, 9.1515047948395]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 4.4825129176681
    viable: true
    reason: ""
    displacement: 72.1884724252258
    remaining: [94.61916827918863, 97.08464856327127, 97.94950804695704, 94.84928744514949]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.476111729287457, 9.7417150640974]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.3833354404665092, 2.1433864020789373]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: D, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [8.406997910953082, 9.453046864325206]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.9301253511691918
    viable: true
    reason: ""
    displacement: 32.67823143520138
    remaining: [278.6681726933329, 388.71876514786834, 127.86492660301295, 294.1238465697202]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}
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
        - {type: P, sign: -1, coords: [4.23529071993935, 5.380591248597145]}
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
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
  - fitness: 1.5540323602675679
    viable: true
    reason: ""
    displacement: 39.55953115407649
    remaining: [292.9095920175055, 397.9501106706554, 225.67419386030477, 378.3294085771192]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: +1, coords: [9.935296515247598, 2.031462759316049]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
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
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.6000580551670573
    viable: true
    reason: ""
    displacement: 8.832485110979992
    remaining: [223.72843234483025, 351.973261449706, 125.44870361701479, 329.486261409466]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: +1, coords: [7.431368202553527, 5.215852923963387]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}
        - {type: T, sign: -1, coords: [9.14980337457543, 7.27607629164744]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}
        - {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.679530827194927
    viable: true
    reason: ""
    displacement: 69.72320802641315
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12140, 4709, 9401]
    cells: 12
    simulated_steps: 35281
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [6.3942167868670134, 0.4580660170921316]}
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
        - {type: P, sign: +1, coords: [0.500750198378451, 5.694341629484043]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [0.7499771945316598, 4.968444950947409]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: P, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: D, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 12.728738902138417
    viable: true
    reason: ""
    displacement: 70.33027844025426
    remaining: [0, 0, 0, 0]
    food_steps: [6431, 12054, 4708, 9349]
    cells: 12
    simulated_steps: 35142
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
  - fitness: 0.8921644391222031
    viable: true
    reason: ""
    displacement: 6.165020850337631
    remaining: [293.37499279690684, 397.2837555553435, 224.30987172640465, 377.4857710751648]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: +1, coords: [0.6622109355659344, 2.3984495601776334]}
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
        - {type: T, sign: -1, coords: [9.217772374363019, 1.011463817801324]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: -1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.54475046762539, 0.425765123859324]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: -1, coords: [5.533940269105111, 9.598275665420678]}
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
  - fitness: 12.483223770654453
    viable: true
    reason: ""
    displacement: 69.33452186605598
    remaining: [0, 0, 0, 0]
    food_steps: [6546, 12450, 4829, 9563]
    cells: 12
    simulated_steps: 35988
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
        - {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}
        - {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}
        - {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}
        - {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}
        - {type: O, role: contraction, sign: -1, coords: [7.464331438263737, 5.476586022590712]}
        - {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}
        - {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}
        - {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.993286924099805, 0.6524953894804293]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.4235650149013417, 1.9553898445250495]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.1016281264765988, 5.405615353076925]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 1.863563228968521
    viable: true
    reason: ""
    displacement: 48.423453985813254
    remaining: [270.81409442281523, 397.2908984576144, 225.56210737382796, 348.29524004484017]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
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
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
        - {type: T, sign: -1, coords: [4.205000306685879, 4.826873031920421]}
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
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: T, sign: +1, coords: [1.8229409290004341, 0.8139550169997811]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.1701762017282196
    viable: true
    reason: ""
    displacement: 69.70542102358353
    remaining: [292.9883874355037, 396.8546833080235, 223.52367505486603, 376.20614169898727]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: +1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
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
        - {type: T, sign: +1, coords: [9.823904039835533, 1.2117304352165947]}
        - {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}
        - {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}
        - {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}
        - {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}
        - {type: P, sign: -1, coords: [8.170118079520467, 5.8508534995193715]}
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
        - {type: P, sign: +1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: P, sign: +1, coords: [1.6594700467027759, 1.3087223111105204]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: +1, coords: [8.10100719150433, 5.713483114746305]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 2.1236868874249812
    viable: true
    reason: ""
    displacement: 36.2868870746807
    remaining: [200.08529811541464, 345.8458925782033, 188.2317185388897, 306.6574323949455]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.476111729287457, 9.7417150640974]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.3833354404665092, 2.1433864020789373]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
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
        - {type: D, sign: -1, coords: [9.189917078807426, 9.783008742112196]}
        - {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [3.1525042788407305, 1.4614945184729948]}
        - {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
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
        - {type: D, sign: +1, coords: [1.5591048949638258, 1.8695452645740682]}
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
        - {type: T, sign: -1, coords: [8.288129572793535, 5.179967991565162]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
  - fitness: 0.744592870810877
    viable: true
    reason: ""
    displacement: 6.287204702899318
    remaining: [308.53489372206866, 394.6809274396888, 261.4170690735384, 387.8275990635479]
    food_steps: [15000, 15000, 15000, 15000]
    cells: 12
    simulated_steps: 62600
    eval_seed: 2703155178905512930
    genome: |
      # animat genome: one element a line (types P T D I O)
      format: animat-genome
      version: 1
      elements:
        - {type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}
        - {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}
        - {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}
        - {type: P, sign: -1, coords: [0.5094076008676761, 2.564131858662199]}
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
        - {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}
        - {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}
        - {type: T, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}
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
        - {type: P, sign: +1, coords: [0.9599920903346288, 2.3135293349614168]}
        - {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}
        - {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}
        - {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}
        - {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}
        - {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}
        - {type: T, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}
        - {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}
        - {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}
        - {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}
        - {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}
        - {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}
        - {type: P, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}
        - {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}
        - {type: P, sign: +1, coords: [6.065010172074174, 6.9966571810215115]}
        - {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}
        - {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}
        - {type: P, sign: -1, coords: [7.1912120595731155, 7.128304223335872]}
        - {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}
        - {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}
        - {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}
        - {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}
        - {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}
        - {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}
        - {type: D, sign: +1, coords: [1.9721224247514586, 9.960745853554558]}
        - {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}
        - {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}
        - {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}
        - {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}
        - {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}
        - {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}
        - {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}
        - {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}
        - {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}
        - {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}
        - {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}
        - {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}
generations_csv: |
  generation,best_fitness,mean_fitness,median_fitness,std_fitness,min_fitness,best_so_far,viable_fraction,mean_genome_size,mean_cells,evaluations,seconds,evaluations_per_second
  0,1.2514491251887743,1.226445937434866,1.2264932674697511,0.0044326069113895901,1.2163228589648365,1.2514491251887743,0.047244094488188976,49.133333333333333,12,1270,249.776,5.085
  1,0.76507636458357686,0.72131279748702337,0.71686124187152267,0.01165974924535064,0.69602940438543059,1.2514491251887743,0.625,49.333333333333336,12,96,6.745,14.232
  2,1.3494948758390914,1.2512926428536084,1.2473816736048573,0.017226602383738319,1.2301010546667559,1.3494948758390914,0.60606060606060608,48.966666666666669,12,99,6.990,14.163
  3,0.98752748595389905,0.88129335322308144,0.8781195681746552,0.031498149469066865,0.83836384327352598,1.3494948758390914,0.66666666666666663,48.68333333333333,12,90,7.649,11.767
  4,1.7348088329086873,1.4956778587900217,1.4956122265881111,0.055230636761967433,1.3382242686552019,1.7348088329086873,0.65217391304347827,47.649999999999999,11.866666666666667,92,8.907,10.329
  5,1.2781366610686531,1.0532410445983846,1.0544135173856959,0.090016193834081104,0.79067213984153173,1.7348088329086873,0.61224489795918369,47.116666666666667,12,98,6.439,15.221
  6,1.6166119381992856,0.84999833765475497,0.83432716658736328,0.18944466810093688,0.35962635087335226,1.7348088329086873,0.65217391304347827,48.149999999999999,12,92,6.144,14.974
  7,1.5917316231714462,1.2964392430354641,1.291304276227855,0.1284276213268456,1.0974335267910176,1.7348088329086873,0.61224489795918369,49.083333333333336,11.800000000000001,98,8.029,12.206
  8,1.66182329577099,0.93501940762442293,0.94531348648858915,0.22619008765277998,0.53074231123514859,1.7348088329086873,0.68181818181818177,48.56666666666667,11.866666666666667,88,6.429,13.688
  9,1.506203512891489,1.1487304613150013,1.1978341624485358,0.17204495147468285,0.82239354964153377,1.7348088329086873,0.65934065934065933,49.600000000000001,11.766666666666667,91,7.566,12.027
  10,1.3275618232412469,0.89521595190742553,0.91106451985225989,0.28873106163189799,0.12162736809040103,1.7348088329086873,0.68965517241379315,51.31666666666667,11.866666666666667,87,5.637,15.434
  11,1.7505988243693311,1.4315008432332905,1.4421053557371124,0.27993339241151932,0.79720187441907386,1.7505988243693311,0.69767441860465118,52.233333333333334,12,86,5.162,16.662
  12,1.5949006449266365,1.240773510711062,1.3642115336969323,0.28164033238861469,0.44502615400504336,1.7505988243693311,0.76923076923076927,52.950000000000003,12,78,5.140,15.176
  13,2.1757108218646364,1.5638151925882966,1.739753583903195,0.28518242303133468,0.79810697925765595,2.1757108218646364,0.77922077922077926,52.916666666666664,12,77,4.886,15.759
  14,2.8814914364658248,2.1574174489759925,2.3784129380329642,0.42884138744895478,0.97171192444498611,2.8814914364658248,0.7407407407407407,52.850000000000001,12,81,5.692,14.230
  15,2.6591609837298411,2.0874242887976115,2.0963328731265354,0.27063717791010378,1.4293458206173608,2.8814914364658248,0.80000000000000004,52.383333333333333,12,75,4.812,15.586
  16,1.8077568091897347,0.98527879948047559,1.0562357836744178,0.55667916151690744,-0.18577502480448393,2.8814914364658248,0.78947368421052633,52.100000000000001,12,76,4.838,15.709
  17,2.2661351160534231,1.798139851664917,1.9189121884708933,0.45172592643529352,0.78035942828006322,2.8814914364658248,0.7407407407407407,52.483333333333334,12,81,4.537,17.852
  18,1.7110066188265851,1.2531189570834413,1.4407944296063835,0.50748000202428933,-0.90248421453529393,2.8814914364658248,0.76923076923076927,53.133333333333333,12,78,4.717,16.535
  19,2.7125117383060822,2.1998244638665247,2.3548264768571037,0.46627691690869533,1.3072966088188334,2.8814914364658248,0.7142857142857143,54.25,12,84,4.698,17.878
  20,2.0917411072091543,1.7259233061483934,1.9463741154536631,0.41399233864300305,0.67423986483687814,2.8814914364658248,0.7407407407407407,53.950000000000003,12,81,5.751,14.085
  21,2.2412332857553512,1.6707604300731351,1.818999141647377,0.51103223297243427,0.70806233381673911,2.8814914364658248,0.66666666666666663,54.483333333333334,11.933333333333334,90,6.667,13.499
  22,2.5111910422289192,2.1526754779539106,2.3221154748630282,0.31999453456029547,1.1479658252372134,2.8814914364658248,0.81081081081081086,54.466666666666669,12,74,5.602,13.209
  23,2.0882661942234733,1.58069152568619,1.8148105860123314,0.55694587823449282,-0.25189543260800462,2.8814914364658248,0.7142857142857143,54.483333333333334,12,84,4.618,18.191
  24,2.4610542683574268,1.9629555092430697,2.1978719312875068,0.50758255215034742,0.86991443121271461,2.8814914364658248,0.75,54.450000000000003,12,80,5.301,15.092
  25,2.1644289840579125,1.7265572125933428,2.0363817526171566,0.51534553750242018,0.55471859386246358,2.8814914364658248,0.77922077922077926,54.43333333333333,12,77,5.141,14.977
  26,2.7248216027087926,2.3242081396472241,2.5527252657916284,0.42840331699384987,1.0583963420796008,2.8814914364658248,0.75,54.266666666666666,12,80,5.063,15.800
  27,2.4151225473990978,2.0568008496627299,2.2971095390509824,0.38304173284247134,0.97999484695299366,2.8814914364658248,0.76923076923076927,54.25,12,78,6.550,11.908
  28,2.9332101923362206,2.3616015153993457,2.6791615830227,0.70222084491661163,0.41449285234525601,2.9332101923362206,0.81081081081081086,54.100000000000001,12,74,7.008,10.559
  29,2.3141725287119752,2.0154591276637785,2.1961705785339172,0.35974986216096738,0.87237581871635228,2.9332101923362206,0.69767441860465118,53.783333333333331,12,86,6.626,12.978
  30,2.5624648018462617,2.2675107736001636,2.4783396499940782,0.39439495000605973,0.98221140241411742,2.9332101923362206,0.72289156626506024,53.883333333333333,12,83,6.391,12.987
  31,2.8826720895741489,2.1358357151762353,2.3061491919952259,0.42053432105992339,0.9311577671886726,2.9332101923362206,0.72289156626506024,54.133333333333333,12,83,6.872,12.078
  32,3.6924631162381463,2.8993906772894311,3.1563241839232381,0.63013412697803561,0.94948850200704316,3.6924631162381463,0.73170731707317072,54.399999999999999,12,82,189.980,0.432
  33,2.6576345000541397,1.9788170274264429,2.1350491650704146,0.48304995241134924,0.56614608948312817,3.6924631162381463,0.82191780821917804,54.783333333333331,12,73,212.732,0.343
  34,2.5618188486890405,1.8550069191058525,2.0801010044503236,0.61839987222777215,0.36317507948288075,3.6924631162381463,0.73170731707317072,55.216666666666669,12,82,240.608,0.341
  35,2.3805211078491206,1.7527403182707246,1.9525073976407521,0.58227387986709678,0.38785897713973516,3.6924631162381463,0.78947368421052633,55.93333333333333,12,76,223.450,0.340
  36,3.1566033230904411,2.2875334019256979,2.5250034780804667,0.7782823776791945,0.44303405850004629,3.6924631162381463,0.78947368421052633,55.783333333333331,12,76,101.414,0.749
  37,2.6174405023802212,2.1287487923389201,2.4040055541352223,0.55253682462352138,0.87495715708367616,3.6924631162381463,0.7407407407407407,55.083333333333336,12,81,5.040,16.073
  38,2.6713211337361149,1.9573086852401231,2.2749162729401524,0.75496473388724417,-0.46121304566283994,3.6924631162381463,0.75,54.200000000000003,12,80,4.854,16.481
  39,3.2833303174380237,2.3882473763257659,2.8450817615292259,0.93353339961617843,-0.32894421640191718,3.6924631162381463,0.63829787234042556,54.399999999999999,12,94,4.825,19.481
  40,2.4551895434396993,1.8018039751518222,2.0745488060571233,0.63895101633923435,-0.0070880949425493611,3.6924631162381463,0.68181818181818177,54.166666666666664,12,88,5.016,17.544
  41,2.5534962503430925,1.8862623156347373,2.0661436100705002,0.62715336648275233,0.28284258483867458,3.6924631162381463,0.759493670886076,54.033333333333331,12,79,5.116,15.441
  42,2.8398660996073346,2.0825716565444119,2.4218176560061395,0.71683036628467789,0.74169359675744517,3.6924631162381463,0.77922077922077926,54.18333333333333,12,77,4.520,17.036
  43,3.2687595986448779,2.6888261950331169,3.0823027058871117,0.68653884956934397,1.1443280574176424,3.6924631162381463,0.66666666666666663,54.633333333333333,12,90,5.070,17.750
  44,2.881105502287113,2.0798129328719535,2.1549922025627466,0.73545902517151851,0.011556052767482394,3.6924631162381463,0.65934065934065933,55.333333333333336,12,91,5.108,17.814
  45,3.5396331265850698,2.5227114074054948,2.3890415492689092,0.81396192967299941,1.1022860576877496,3.6924631162381463,0.759493670886076,55.266666666666666,12,79,5.318,14.854
  46,2.8094747725942835,2.1206919359698704,2.4433478881294204,0.6876150521962503,0.91227289594189509,3.6924631162381463,0.68965517241379315,54.68333333333333,12,87,4.731,18.388
  47,3.0099977267418589,2.1953663835007915,2.4503281663747529,0.7737999741134769,0.50652301270661515,3.6924631162381463,0.8571428571428571,54.43333333333333,12,70,4.762,14.700
  48,3.1895419171784898,2.4282095212164636,2.5869369652920398,0.72199744296974977,0.99657579219506442,3.6924631162381463,0.64516129032258063,54.200000000000003,12,93,4.832,19.248
  49,2.9409770860246987,2.1868974552033982,2.3736087564576023,0.72456883824418317,0.81013509449190391,3.6924631162381463,0.80000000000000004,53.983333333333334,12,75,4.631,16.194
  50,3.3185938356067317,2.723005300349564,3.1076647216645421,0.66559315164889132,1.4154715061282417,3.6924631162381463,0.77922077922077926,54.016666666666666,12,77,6.309,12.204
  51,2.2005991999624674,1.5178795824573046,1.6089631941114013,0.62386305372858408,0.50211509800029819,3.6924631162381463,0.64516129032258063,53.799999999999997,12,93,5.053,18.406
  52,3.1797125136608684,2.1936841664138238,2.7235444408169771,0.98575466295822256,0.10291500409246129,3.6924631162381463,0.73170731707317072,54.133333333333333,12,82,6.155,13.322
  53,3.1170178147291985,2.127101111685493,2.4161371060331445,0.89283705908552213,-0.42620715110116869,3.6924631162381463,0.61224489795918369,54.266666666666666,12,98,4.659,21.034
  54,3.1662904317963965,2.1277660679231265,2.637174580343558,0.99340695221361974,-0.67364623927849987,3.6924631162381463,0.8571428571428571,55.06666666666667,12,70,5.301,13.206
  55,3.0384080627401095,2.0273981008715576,2.2139528766912235,0.85181013969853325,-0.089321502463800162,3.6924631162381463,0.80000000000000004,55.033333333333331,12,75,4.683,16.014
  56,2.9633196182918615,1.7628684524336136,1.5581909815500732,0.8920206845751999,-0.70489886069080687,3.6924631162381463,0.65217391304347827,55.416666666666664,12,92,4.984,18.458
  57,3.3947241898045935,2.3657576287924322,2.6913220122143331,1.0427807133565909,-1.5535577685480915,3.6924631162381463,0.6741573033707865,56.68333333333333,12,89,5.453,16.320
  58,3.0270413043857318,1.7587741075646321,1.8392535747950665,1.0622592583504802,-1.0410523582729854,3.6924631162381463,0.7142857142857143,56.31666666666667,12,84,5.173,16.239
  59,3.6403581715583444,2.5001158265939378,2.7192216073422775,1.0495784123604683,-0.96844249067182941,3.6924631162381463,0.78947368421052633,56.600000000000001,12,76,5.115,14.858
  60,2.9472329393456538,2.0932610629538271,2.4272689272690515,0.81938670296751959,-0.40864996551664257,3.6924631162381463,0.7407407407407407,56.516666666666666,12,81,4.918,16.469
  61,2.9596234074515522,1.8093102832171932,2.212886852104806,1.1460924431544008,-1.3701988481265208,3.6924631162381463,0.73170731707317072,57.533333333333331,12,82,5.632,14.560
  62,3.55594516178102,2.6105816679430842,3.3373503577938251,0.9869026745445606,0.71182355856193236,3.6924631162381463,0.66666666666666663,57.883333333333333,12,90,6.184,14.553
  63,2.6292724466373967,1.9499950017066918,2.2705469745265487,0.66072090251791815,0.66440188489518393,3.6924631162381463,0.75,57.916666666666664,12,80,5.095,15.701
  64,2.8178176470937624,1.6216388438159821,1.8104843536190778,1.1309621693630458,-1.7385911723142566,3.6924631162381463,0.625,58.333333333333336,12,96,4.988,19.247
  65,3.4738612801581557,2.4238768686844239,2.725260885019912,1.018815290515253,-1.5892006794866065,3.6924631162381463,0.75,58.383333333333333,12,80,6.717,11.910
  66,3.3806966600291108,2.3065157483638945,2.1980784307908987,0.85191812656045574,0.41212628703272058,3.6924631162381463,0.69767441860465118,58.06666666666667,12,86,6.251,13.757
  67,3.5150304079023491,2.3648641103783623,2.8477352966874445,1.2993515673410068,-1.9686168296537152,3.6924631162381463,0.65217391304347827,57.75,12,92,6.186,14.871
  68,3.1647592682421308,2.1007202897805781,2.4969769721293655,1.0949933904767215,-2.0189469027875759,3.6924631162381463,0.75,57.733333333333334,12,80,5.180,15.443
  69,3.1687328073127414,2.1475936214689395,2.1735985222312424,0.91398560734649748,-0.095563975759773601,3.6924631162381463,0.72289156626506024,57.833333333333336,12,83,6.380,13.010
  70,2.8425845856488277,1.883282687364489,1.9622467449347742,0.80665742424068865,-0.48471803215983378,3.6924631162381463,0.6741573033707865,57.883333333333333,12,89,7.464,11.923
  71,3.5483166701048621,2.5083884822250351,2.7970657897635172,1.0655088056858357,-0.55574067937230942,3.6924631162381463,0.6741573033707865,57.899999999999999,12,89,200.366,0.444
  72,3.4844294811061731,2.4052565819430174,2.57495291245049,1.125107290775579,-1.6407480740878013,3.6924631162381463,0.7142857142857143,58.25,12,84,201.488,0.417
  73,3.5173260969101365,2.4896816222152132,2.8249422476720376,1.0283375609952587,-1.762234503148941,3.6924631162381463,0.65934065934065933,58.18333333333333,12,91,221.134,0.412
  74,3.8652761359859791,2.6758653110633821,3.1743264873242216,1.2151974935423455,-1.3585409571835729,3.8652761359859791,0.7407407407407407,58.950000000000003,12,81,233.537,0.347
  75,3.690146019075351,2.5862607669441382,2.6916724186688485,0.91857950695176904,0.48634502536161611,3.8652761359859791,0.72289156626506024,59.350000000000001,12,83,254.563,0.326
  76,3.6226719661998414,2.601725453831834,2.5715000197069413,0.86203609673132242,0.89700400021483584,3.8652761359859791,0.759493670886076,59.31666666666667,12,79,230.424,0.343
  77,3.570283586497581,2.415718655358015,2.1845838726301299,0.99276242064712161,-0.17340419263130913,3.8652761359859791,0.72289156626506024,59.666666666666664,12,83,116.872,0.710
  78,3.6481931592897423,2.5913448145170519,3.0321972576286482,1.0278805076772703,-0.31774601718060769,3.8652761359859791,0.68181818181818177,58.766666666666666,12,88,4.482,19.635
  79,3.9246667522913246,2.5017860249836676,2.5423297435431547,1.0731653431063963,0.64181984560134564,3.9246667522913246,0.66666666666666663,58.43333333333333,12,90,4.828,18.643
  80,3.6098769394008734,2.4450662688933713,2.3836058363937394,0.84282645197079664,1.0729045183048302,3.9246667522913246,0.7407407407407407,58.31666666666667,12,81,4.692,17.262
  81,3.8642454171826341,2.4404119622481328,2.4147164041440821,1.1053609883812969,-0.6230455949528797,3.9246667522913246,0.64516129032258063,57.916666666666664,12,93,5.024,18.512
  82,3.8693985326325202,2.2653460583914815,2.6754345012991525,1.4291402844420118,-0.73389622416441269,3.9246667522913246,0.73170731707317072,58.06666666666667,12,82,4.861,16.867
  83,3.250297880738263,2.4483976413300401,2.9164606343556327,0.88150526964751985,0.31530858907794235,3.9246667522913246,0.70588235294117652,58.100000000000001,12,85,4.753,17.884
  84,3.2974438325203197,2.0965855237277444,2.2963474743278085,1.1315310666367466,-1.2689318008867583,3.9246667522913246,0.69767441860465118,57.916666666666664,12,86,4.543,18.932
  85,3.4595197735909768,2.1942548592419659,2.4583805653073023,1.2272350161144712,-1.2573031486818587,3.9246667522913246,0.70588235294117652,58.200000000000003,12,85,4.807,17.682
  86,3.4501951444557628,2.1874205501309008,2.3649151783624336,1.0556470059756657,0.58732133291498678,3.9246667522913246,0.72289156626506024,57.93333333333333,12,83,4.942,16.796
  87,4.1618529151046779,2.8273639099516781,3.2549400047587902,1.2553862308584727,-0.44256941028850827,4.1618529151046779,0.76923076923076927,58.06666666666667,12,78,4.864,16.035
  88,3.7546453299013804,2.4752183832966965,2.7096053641986813,1.2000169099797604,-0.81945160877832879,4.1618529151046779,0.6741573033707865,58.049999999999997,12,89,6.223,14.302
  89,3.8460347476123422,2.8043362712141708,3.1225218702945212,0.97479261164625242,1.0089371738000228,4.1618529151046779,0.759493670886076,58,11.85,79,5.136,15.382
  90,4.281867390844071,2.6932717732601374,2.9537028790062791,0.87223418941962716,1.1842690944086294,4.281867390844071,0.77922077922077926,58,12,77,4.817,15.986
  91,4.5543241697242607,2.5075101659932608,2.1975133372274702,1.2447693592123152,-1.4446230956989208,4.5543241697242607,0.69767441860465118,58.200000000000003,12,86,5.281,16.283
  92,4.4980299763402671,2.8698402945039776,3.2775285658612487,1.1287471054888512,0.28527621176473855,4.5543241697242607,0.7407407407407407,58.133333333333333,12,81,4.751,17.049
  93,4.9185418627813915,2.5946181041296317,2.3661757929360681,1.4645679364088988,-2.6924602765620413,4.9185418627813915,0.64516129032258063,58.033333333333331,12,93,4.652,19.993
  94,5.1754864642510352,3.0395637439801484,3.0497422898911921,1.3888654339462734,-0.44876037860774942,5.1754864642510352,0.68965517241379315,58.216666666666669,12,87,4.805,18.104
  95,5.3958853917185428,3.5049007388983897,3.8330014973328383,1.4739649943226401,-0.56929056576350812,5.3958853917185428,0.68965517241379315,58.5,12,87,4.831,18.010
  96,5.03183788588185,3.4894237542954083,4.0858170413699142,1.4036761017899433,0.5476411198541824,5.3958853917185428,0.5357142857142857,59.366666666666667,12,112,4.510,24.831
  97,5.7458657424933426,4.061306635993339,4.5434975570524401,1.6060939675462096,0.88719500951491848,5.7458657424933426,0.63157894736842102,59.350000000000001,12,95,4.646,20.446
  98,4.9418368116508065,3.4700231761986351,3.6858914250266697,1.3939137396504633,0.71128781070678304,5.7458657424933426,0.60606060606060608,59.983333333333334,12,99,4.785,20.689
  99,5.8994087180238095,4.6028989286756241,5.3483298259067844,1.652393019279323,-2.9234496757336474,5.8994087180238095,0.65934065934065933,60.116666666666667,12,91,4.549,20.005
  100,0.87561298377569119,0.10066930629260316,0,0.26270205316806355,-0.12700148128973887,5.8994087180238095,0.011428571428571429,60.200000000000003,11.449999999999999,1050,50.605,20.749
  101,1.6265131772598957,0.73277145296246904,0.79276905373595019,0.26986023903517564,0.17774701661866327,5.8994087180238095,0.33149171270718231,60.31666666666667,12,181,11.515,15.719
  102,2.4252750548512005,1.6215605522596286,1.6474812391530826,0.3108597923453057,0.80964377295605661,5.8994087180238095,0.6741573033707865,59.966666666666669,12,89,6.336,14.047
  103,1.9865466239675862,1.4812931492945354,1.4918070128617962,0.29105740756944831,0.858602435249604,5.8994087180238095,0.65217391304347827,59.81666666666667,12,92,6.120,15.033
  104,2.1876629185382725,1.6059041152377036,1.5628334377140067,0.3769294165033038,0.28840183693631349,5.8994087180238095,0.60606060606060608,59.916666666666664,12,99,6.722,14.727
  105,2.4065282687679277,1.8772352255090214,1.9849692370233005,0.35560228055409793,0.96244912804828675,5.8994087180238095,0.61224489795918369,60.200000000000003,12,98,6.487,15.107
  106,1.9556018387985765,1.3221583974396565,1.3997164679044958,0.41922062700051038,-0.12551001706510784,5.8994087180238095,0.759493670886076,61.033333333333331,12,79,5.896,13.398
  107,2.2700643071671895,1.3887973059423238,1.4236919537992945,0.52506551549874503,0.086507844349037466,5.8994087180238095,0.56074766355140182,61.633333333333333,12,107,6.786,15.768
  108,2.2559497611376549,1.7945435177799915,1.8951274717979223,0.34971313169923984,0.97008775631055566,5.8994087180238095,0.52631578947368418,61.983333333333334,12,114,7.296,15.624
  109,1.9797408311058051,1.5741414521911452,1.7616124419337817,0.35997688361308178,0.68364639172306529,5.8994087180238095,0.61855670103092786,62.18333333333333,12,97,6.683,14.514
  110,1.8504358769907205,1.2724696598088816,1.2622968569172675,0.42285169618754459,0.39180902462044698,5.8994087180238095,0.59405940594059403,63.283333333333331,12,101,63.977,1.579
  111,2.5776035627532878,1.7794413339219284,1.7008029868319285,0.52872326047982865,0.45957644852883639,5.8994087180238095,0.4580152671755725,62.866666666666667,12,131,354.063,0.370
  112,2.3772001379702878,1.6163703655401158,1.7664099024156379,0.55140099793738973,-0.3757913169559598,5.8994087180238095,0.5,62.950000000000003,12,120,10.782,11.130
  113,2.518638918919792,1.6745394261244484,1.5666172431398928,0.52612034457295986,0.81100890405108628,5.8994087180238095,0.5714285714285714,63.68333333333333,12,105,9.233,11.372
  114,2.4806212481923056,1.8003978391039324,1.7552719298210209,0.44493226007990327,0.7824319034611108,5.8994087180238095,0.4838709677419355,64.549999999999997,12,124,10.357,11.972
  115,2.7921163362328363,2.1786347231396617,2.1227523727411177,0.42471982452676155,1.0758687920166938,5.8994087180238095,0.55045871559633031,64.349999999999994,12,109,2675.802,0.041
  116,2.4719443117993771,1.8399840963837402,2.0225899087669648,0.57226821499241676,0.44852775801556166,5.8994087180238095,0.57692307692307687,64.466666666666669,12,104,268.084,0.388
  117,2.3793381979859225,1.7867324857002584,1.7242385442981443,0.40275543593307878,1.0753102357545865,5.8994087180238095,0.47619047619047616,64.566666666666663,12,126,7.813,16.128
  118,2.4790342601876825,1.7077368959092387,1.6156922366513629,0.56675154510572878,0.53644445320461365,5.8994087180238095,0.55555555555555558,64.75,12,108,9.460,11.417
  119,2.8037815362626199,1.7587999066136943,1.7256015853724471,0.68751517974361109,0.047076893779593454,5.8994087180238095,0.50420168067226889,65,12,119,8.237,14.447
  120,2.9345904162551499,2.1669636543612532,2.1963780337950083,0.35392111730932552,1.1142575995573964,5.8994087180238095,0.51724137931034486,65.11666666666666,12,116,8.741,13.271
  121,2.7315851515530807,1.7718672810280214,1.7196153497676774,0.46752289209499204,0.89219765535631801,5.8994087180238095,0.44444444444444442,65.400000000000006,11.833333333333334,135,8.757,15.416
  122,2.0656246701034227,1.23074301259182,1.1408295240421804,0.52061812158450704,0.063906700419295637,5.8994087180238095,0.49180327868852458,65.283333333333331,12,122,216.931,0.562
  123,2.5307324785590608,1.8114966593517055,1.7039127522505244,0.46868551896872662,0.858703939418199,5.8994087180238095,0.45454545454545453,64.799999999999997,12,132,255.682,0.516
  124,2.3538326885261074,1.6969346108184729,1.552897944743012,0.44741601139703985,0.78747066330027293,5.8994087180238095,0.53097345132743368,64.700000000000003,12,113,6.874,16.439
  125,3.1598793735765436,2.3568125829736832,2.2970054026093036,0.56412216970901607,0.78404631961704074,5.8994087180238095,0.57692307692307687,64.683333333333337,12,104,8.155,12.752
  126,2.9410162015206454,2.0055804319693484,2.0622152057228069,0.62404932035690819,0.51599449876168602,5.8994087180238095,0.48780487804878048,65.150000000000006,12,123,8.750,14.057
  127,3.2049900625240224,2.2287993283489529,2.0337968205764438,0.70055674471993334,0.44381590510544644,5.8994087180238095,0.49180327868852458,65.033333333333331,12,122,7.901,15.442
  128,3.7021211015477062,2.2001235640960077,2.1312397331624702,0.52399929049893157,0.98449917413159649,5.8994087180238095,0.61224489795918369,64.88333333333334,12,98,7.468,13.123
  129,3.6915520855174409,2.1036987166196965,1.95414266126793,0.64044304079687164,0.30070638078983647,5.8994087180238095,0.61855670103092786,64.900000000000006,12,97,7.072,13.715
  130,3.6340605866664575,1.9986985071488281,1.8425787226599244,0.70745105765655436,-0.13378210627277864,5.8994087180238095,0.52173913043478259,64.983333333333334,12,115,7.146,16.093
  131,3.7153396814571149,2.0496936725537678,1.853054926038205,0.84575614326131365,0.33670767613804853,5.8994087180238095,0.59999999999999998,65.13333333333334,12,100,7.824,12.781
  132,3.7539853216330217,2.256284630820574,2.0383049581702801,0.81823521042668346,0.72151040008182843,5.8994087180238095,0.54545454545454541,65.099999999999994,11.966666666666667,110,8.442,13.031
  133,3.6833652729981701,2.1643059844589163,1.7575757798779672,0.9569083045380623,0.73007438005408076,5.8994087180238095,0.64516129032258063,64.900000000000006,12,93,6.924,13.432
  134,3.7200147065991436,2.2245843280038651,2.0992249609046159,1.1448698753377702,0.63560194244168577,5.8994087180238095,0.66666666666666663,65.049999999999997,11.966666666666667,90,6.931,12.985
  135,6.0934753808643976,2.6782184707326118,2.1834202035093941,1.1424622239842959,0.60046905198581058,6.0934753808643976,0.68965517241379315,65.13333333333334,11.933333333333334,87,8.737,9.958
  136,4.4350371534888176,1.8206481245759023,1.4424116255294912,1.1091106764263485,-0.058481934571413485,6.0934753808643976,0.49180327868852458,65.033333333333331,11.916666666666666,122,7.856,15.530
  137,5.1993928403440171,2.5448421385002029,2.0252634535645146,1.1469835224434095,0.39828706065703723,6.0934753808643976,0.68181818181818177,65.333333333333329,12,88,7.173,12.269
  138,3.8478036034535079,1.8661811255984102,1.2483746748824778,1.2155676100164596,0.091926206451013848,6.0934753808643976,0.55555555555555558,64.916666666666671,12,108,8.547,12.636
  139,5.2369337657137187,2.8007941623466173,2.672277603376715,1.4477827315513485,0.37252721767992836,6.0934753808643976,0.54054054054054057,64.150000000000006,12,111,17.540,6.328
  140,4.0683592226731689,2.4160245692408622,2.0703840330297902,1.1537679670256142,0.96103555580168887,6.0934753808643976,0.47619047619047616,62.983333333333334,12,126,11.459,10.996
  141,4.5429313130143241,2.44781335467838,1.7776159139898446,1.2474500439197049,0.40077294550982201,6.0934753808643976,0.56603773584905659,62.93333333333333,11.933333333333334,106,9.384,11.295
  142,4.635636632543358,2.6119813769541897,1.9350646432427292,1.115483234150719,1.3471164769138113,6.0934753808643976,0.56603773584905659,62.633333333333333,12,106,7.068,14.996
  143,5.8547489313341785,2.5315246650439844,1.62984257238704,1.7524314309390958,-0.08856394810865198,6.0934753808643976,0.59405940594059403,62.733333333333334,12,101,6.652,15.183
  144,6.423244743617099,3.0490431793473221,2.0127678752187186,1.8205080509312603,0.89884408949925021,6.423244743617099,0.51282051282051277,62.5,12,117,9.925,11.788
  145,3.580346203056767,2.1428466353115145,1.6103029687239745,0.94515340871520626,1.0718625643769264,6.423244743617099,0.52631578947368418,62.616666666666667,12,114,8.431,13.522
  146,5.2958457076808854,2.8665696591219456,2.2823415174218944,1.7979342482590988,-0.22199494447741724,6.423244743617099,0.60606060606060608,63.466666666666669,11.916666666666666,99,6.687,14.805
  147,4.074684721551364,2.0815939881502969,1.4686264909370097,1.1532793104413432,0.70067183619614282,6.423244743617099,0.53097345132743368,62.950000000000003,12,113,8.825,12.805
  148,6.0359111738527789,2.5591989457320548,1.6519544246109334,1.6690213629782995,0.67885480052503122,6.423244743617099,0.5357142857142857,63.100000000000001,11.883333333333333,112,6.527,17.160
  149,7.5964335241709184,3.0337851377321274,1.9690704039357299,2.1625217359499374,0.13933945650549906,7.5964335241709184,0.56603773584905659,63.716666666666669,12,106,7.109,14.911
  150,4.055786471176984,1.8392424272318377,1.174416868653021,1.2401950539829596,0.13463718961245441,7.5964335241709184,0.61855670103092786,63.18333333333333,11.966666666666667,97,7.183,13.504
  151,5.8148019323105036,3.0698160111967314,2.3732918436132513,1.9566013626724517,0.66190778448618603,7.5964335241709184,0.55045871559633031,63.333333333333336,12,109,7.784,14.004
  152,7.8750133618784766,3.6840963013394723,2.1713093776226229,2.4607591089310179,1.353772354487861,7.8750133618784766,0.58252427184466016,62.716666666666669,11.933333333333334,103,7.997,12.879
  153,8.8339306475609725,3.9267457933964915,2.4798381075685354,2.6719916354106448,1.0089062784925642,8.8339306475609725,0.56074766355140182,62.633333333333333,11.833333333333334,107,6.691,15.991
  154,4.8439433459743313,2.0416456187638006,1.3631683669449348,1.5241030981384913,-0.1090774646988939,8.8339306475609725,0.6741573033707865,62.450000000000003,11.966666666666667,89,7.949,11.196
  155,8.6019892618088711,3.8119889355179906,1.9753209156253655,2.9783226213365186,0.63581904910019871,8.8339306475609725,0.5357142857142857,62.083333333333336,11.866666666666667,112,7.073,15.835
  156,7.0754870586516478,3.0988078237634218,1.6275432806781835,2.4032172463350712,0.49809956619552509,8.8339306475609725,0.64516129032258063,61.799999999999997,11.916666666666666,93,6.214,14.965
  157,4.8458713768176125,2.2258978126749844,1.4968336330285512,1.4685074798584645,0.58549730610845718,8.8339306475609725,0.63829787234042556,61.716666666666669,12,94,6.700,14.031
  158,10.029034111798781,4.1205331583122193,2.2133257428149031,2.8825093245265392,1.2682118701491794,10.029034111798781,0.66666666666666663,62.200000000000003,12,90,7.129,12.625
  159,4.3394314734292472,2.0936259335501153,1.4646636773247721,1.2063732878995899,0.21807930540915904,10.029034111798781,0.56603773584905659,62.43333333333333,11.966666666666667,106,6.519,16.261
  160,10.409920777216648,4.33330642293783,3.1332624845881449,2.7027168617377115,1.0031267532482389,10.409920777216648,0.54545454545454541,62.716666666666669,12,110,6.721,16.367
  161,9.7180870111641848,4.0978111067178959,2.0318944575316085,2.9351444110314047,0.85129688795158032,10.409920777216648,0.56074766355140182,63.633333333333333,11.933333333333334,107,6.656,16.075
  162,7.3797129553179897,2.738140008778311,1.6429477976982194,2.0582409070445924,0.58530891256723083,10.409920777216648,0.5,63.93333333333333,11.983333333333333,120,7.294,16.452
  163,10.312753677830852,4.2905618620075918,2.0866078298226363,3.6762790165655219,0.43101546184178274,10.409920777216648,0.56603773584905659,64.016666666666666,12,106,6.818,15.548
  164,10.524753677830851,4.6809672214798184,2.4297456709630416,3.6532279552777638,0.4941099122947275,10.524753677830851,0.54054054054054057,64.266666666666666,12,111,7.497,14.805
  165,9.2831957581080751,3.8278945953348233,1.853254496013977,3.4369802083647318,-1.6071951677877825,10.524753677830851,0.65217391304347827,64.516666666666666,12,92,7.701,11.946
  166,7.6979036647601671,3.2747509892430298,1.6234378820535666,2.6121708352159501,-0.039272300469748389,10.524753677830851,0.63157894736842102,64.799999999999997,12,95,6.490,14.637
  167,8.9601868398947921,4.9926591390943225,4.5255433324615595,3.4235469081601977,0.89833735196938458,10.524753677830851,0.69767441860465118,64.733333333333334,12,86,5.699,15.090
  168,10.737520828795073,5.3813528459653241,2.4170319342222046,4.1501148640007095,0.67361057159001481,10.737520828795073,0.61855670103092786,64.983333333333334,12,97,5.869,16.527
  169,8.7325728742162081,4.4201654488319759,2.6199613699026267,3.3278505070346931,0.53455446015054753,10.737520828795073,0.59999999999999998,64.933333333333337,11.966666666666667,100,5.607,17.835
  170,7.5559406871100485,2.8422483068139277,1.280834613735375,2.7761379643133872,-0.064759793597410575,10.737520828795073,0.63829787234042556,65.049999999999997,12,94,5.861,16.039
  171,9.5866073537767154,4.1117096429136044,2.1774492483657308,3.3926860813735105,0.97249226849159942,10.737520828795073,0.54054054054054057,64.950000000000003,12,111,6.451,17.207
  172,9.2492091254138344,4.5969944839462364,2.4000840038186491,3.5589343585550099,0.2052951646416612,10.737520828795073,0.64516129032258063,65.049999999999997,12,93,8.799,10.569
  173,9.140531225826992,4.3771627408976306,2.331841763862335,3.2128263086171831,0.98411680098327659,10.737520828795073,0.625,65.083333333333329,12,96,7.754,12.380
  174,10.619407353776715,4.9487297983559548,2.1757123225337396,4.1075530702419707,-0.059294316342996645,10.737520828795073,0.53097345132743368,65.266666666666666,12,113,7.073,15.977
  175,8.5137895400128816,3.5161147202903393,1.5753015725361672,3.3277196106040345,-0.52928881784390902,10.737520828795073,0.66666666666666663,64.683333333333337,11.933333333333334,90,6.711,13.411
  176,8.9877117279365937,3.4454456387649031,1.743837489841469,3.2236387022863755,0.18071716086556111,10.737520828795073,0.56603773584905659,64.75,12,106,7.404,14.317
  177,11.380362703422968,5.347161750734565,2.4908022306489848,4.2333719899168667,0.56879582100803616,11.380362703422968,0.55045871559633031,65.13333333333334,11.949999999999999,109,7.439,14.652
  178,11.539562703422966,6.1406993764815088,3.4352820801213779,4.2948361683328837,1.0394332634032513,11.539562703422966,0.61224489795918369,64.966666666666669,12,98,6.951,14.099
  179,10.407562703422967,5.3922854546999783,2.3317865387872247,4.1200047775554456,0.68469248015380002,11.539562703422966,0.60606060606060608,65.049999999999997,12,99,6.237,15.872
  180,9.4178124530450056,4.7867509834115882,2.0943642568888849,3.6274502934451585,1.0293298160440387,11.539562703422966,0.58823529411764708,64.966666666666669,11.966666666666667,102,7.073,14.421
  181,11.823016051461405,5.1858328482723977,2.4276768283756525,4.3823179613131336,0.59754311029279217,11.823016051461405,0.625,64.86666666666666,11.966666666666667,96,6.977,13.760
  182,10.20081667435149,4.0693771140619841,1.6939943306773078,3.7847989924091689,0.82011402615196338,11.823016051461405,0.5714285714285714,64.933333333333337,12,105,6.663,15.758
  183,6.8637125796129475,3.5007386425459597,1.9578436739371352,2.6777130293729852,0.27487163964534134,11.823016051461405,0.52631578947368418,65.183333333333337,12,114,7.405,15.395
  184,11.645119617421489,4.8147169937595322,2.1124381988301759,4.1468389234319849,0.62292374636940417,11.823016051461405,0.56603773584905659,65.13333333333334,12,106,6.201,17.095
  185,9.5035196174214889,3.7284945791743476,1.6480891804699467,3.5515028173026915,-0.018280061010481852,11.823016051461405,0.65934065934065933,64.933333333333337,12,91,6.136,14.831
  186,8.6752529507548228,3.2969265625343533,1.4349596688610156,3.1539335881505406,-0.023225125004445513,11.823016051461405,0.53097345132743368,65.233333333333334,11.85,113,7.131,15.847
  187,11.143154722378416,4.7718168159738097,2.0376009511188986,4.2125338259097411,-0.55362484015508417,11.823016051461405,0.5357142857142857,65.083333333333329,12,112,6.490,17.258
  188,10.356319617421487,4.4926563209988482,2.0714604544153374,3.7805054956663415,-1.1357847946421589,11.823016051461405,0.53097345132743368,65.433333333333337,12,113,7.053,16.022
  189,8.0088529507548234,3.0653192004573211,1.4511815040098317,2.8354459003851744,0.0056641738001664832,11.823016051461405,0.50847457627118642,65.416666666666671,11.949999999999999,118,6.204,19.020
  190,9.4286206676316802,4.0463380893265812,1.8436922058513074,3.4466023082555504,0.12854827903899824,11.823016051461405,0.48780487804878048,65.049999999999997,12,123,6.434,19.117
  191,8.02702066763168,3.4359514480031979,1.484351890579759,2.9370512234193531,0.82756173508858089,11.823016051461405,0.58252427184466016,65.083333333333329,11.949999999999999,103,6.284,16.390
  192,9.4461808800452225,5.1332631667990771,2.7455773858228305,3.8120219300736546,0.67020603608544693,11.823016051461405,0.61224489795918369,65.266666666666666,12,98,5.968,16.421
  193,11.447953040848564,5.5376625650741538,2.5834958042552412,4.4733952487134792,0.88392436158843757,11.823016051461405,0.61224489795918369,64.86666666666666,12,98,6.056,16.181
  194,10.639478678450269,5.9101349319503953,3.7280460415710737,4.2152862511860718,1.1279709872505777,11.823016051461405,0.54545454545454541,64.549999999999997,12,110,6.085,18.077
  195,9.898763779897763,5.9402789199934425,6.2866745784884035,3.8532640584544011,0.37404220919027087,11.823016051461405,0.63157894736842102,64.88333333333334,12,95,5.945,15.981
  196,10.601220476628349,5.2456087462133612,2.9074356311498506,3.6723121150421529,1.127252413054896,11.823016051461405,0.56074766355140182,64.86666666666666,12,107,6.180,17.314
  197,13.048687143295018,8.3870042698068072,11.520707186390325,4.5519758165288176,1.5934847241791379,13.048687143295018,0.56074766355140182,65.466666666666669,12,107,5.525,19.368
  198,11.151443934077772,5.6219621436591476,4.0375632651164679,4.1719356280155786,0.16620901939436061,13.048687143295018,0.59999999999999998,65.766666666666666,12,100,6.799,14.709
  199,13.233111177629459,6.5174394255419958,3.6739854623443184,4.9638822479977369,0.12127644761082501,13.233111177629459,0.58823529411764708,66.233333333333334,12,102,7.081,14.405
  200,10.630177844296124,5.4839978133194771,5.2122335352426168,3.7887731021307025,0.59926905847049716,13.233111177629459,0.61224489795918369,67.083333333333329,12,98,6.710,14.606
  201,12.300577844296125,5.7837633547649068,2.5864817393407376,4.5075681655615218,1.3382561354951539,13.233111177629459,0.7142857142857143,67.916666666666671,12,84,5.596,15.010
  202,11.133175014139383,5.1255197695046579,2.1144249452604171,4.1920941964180347,-0.5715821152006143,13.233111177629459,0.63157894736842102,68.083333333333329,12,95,6.388,14.872
  203,12.525735389624916,7.0020298517754558,7.2495614754588438,4.9302284133606475,1.0082811833212897,13.233111177629459,0.63829787234042556,68.38333333333334,12,94,5.387,17.448
  204,12.203335389624918,7.3149781768707296,9.9961030101793096,4.8705068915261567,0.17409098997602912,13.233111177629459,0.54545454545454541,68.86666666666666,12,110,5.770,19.065
  205,12.41711117762946,6.3303193677265934,2.6304990933744126,5.0125591379878864,1.0177241991278381,13.233111177629459,0.64516129032258063,69.683333333333337,12,93,6.397,14.538
  206,13.568582295484447,8.7234337269668973,13.262414602849438,5.368666629319593,1.4445693617022402,13.568582295484447,0.52173913043478259,68.966666666666669,12,115,5.602,20.528
  207,13.942850496472118,7.2429423780692153,4.6390726068219834,5.1791774539570072,1.3742717026656774,13.942850496472118,0.52631578947368418,68.833333333333329,12,114,6.171,18.472
  208,12.397015663013587,6.2087724784120573,3.4539587459357763,4.8634199820116741,-0.33104442743702145,13.942850496472118,0.60606060606060608,69.483333333333334,12,99,5.776,17.139
  209,13.268262956511352,7.5911765628619481,9.9227755674038249,5.2264326402078565,0.65200056536183038,13.942850496472118,0.6741573033707865,69.799999999999997,12,89,5.390,16.514
  210,13.946118383809823,7.759184614881443,9.2906172086997092,5.4587094158323159,-0.11428148555978468,13.946118383809823,0.57692307692307687,70.650000000000006,12,104,5.572,18.666
  211,11.173851717143156,5.9639979433243724,8.5016640081047434,4.5111042360457159,0.27406616159148445,13.946118383809823,0.59405940594059403,72.216666666666669,12,101,5.906,17.101
  212,12.499627184141282,7.1036389046600554,7.6845596378265641,4.9230676907768549,-0.51447111972703263,13.946118383809823,0.51282051282051277,73.333333333333329,12,117,6.062,19.299
  213,14.183360517474616,7.3815988066901115,3.9977808264783512,5.6545299810380518,0.44709518257202818,14.183360517474616,0.56074766355140182,73.583333333333329,12,107,5.937,18.024
  214,13.322385050476491,7.4718382275384849,5.9746403176316649,5.1754091226191976,1.047339632669396,14.183360517474616,0.68965517241379315,74.200000000000003,12,87,6.286,13.841
  215,13.714571587220449,8.1191768213391278,10.515868329647919,5.5662038896559602,1.0872265374085126,14.183360517474616,0.56074766355140182,74.650000000000006,12,107,6.188,17.293
  216,13.169081725891354,7.5861636454274066,9.220109891903153,5.5179799881828142,0.71713229049989446,14.183360517474616,0.61855670103092786,75.200000000000003,12,97,5.598,17.329
  217,11.901701603716052,6.8182192216630861,10.258261598570806,4.8976463946603106,0.17636446871466227,14.183360517474616,0.64516129032258063,74.733333333333334,12,93,6.818,13.641
  218,13.837168270382719,7.6216154067288544,5.1582004189196766,5.6048640140176316,1.1879001989968385,14.183360517474616,0.61224489795918369,74.816666666666663,12,98,8.380,11.695
  219,11.938501603716052,6.3287115950036421,3.4260879904677592,5.1456085335985673,0.22579272207361878,14.183360517474616,0.56603773584905659,74.650000000000006,12,106,7.497,14.139
  220,13.892605790169354,7.7156017876012806,7.9925516168740769,5.5042451259587208,0.61123588474507606,14.183360517474616,0.63157894736842102,74.816666666666663,12,95,5.956,15.950
  221,13.171211056475236,7.5186927845302591,7.0462945305806084,5.216571554259918,1.1207800898929643,14.183360517474616,0.65217391304347827,74.733333333333334,12,92,8.978,10.247
  222,12.923453503737525,5.8093148906516632,2.1082008225357205,5.2222798674689139,0.38010999623675917,14.183360517474616,0.54545454545454541,75.083333333333329,12,110,6.154,17.875
  223,14.514801712561376,8.7895921730855129,12.708223543297487,5.7923748247935078,0.98414840465352504,14.514801712561376,0.61855670103092786,75.599999999999994,12,97,5.467,17.744
  224,12.574642545127539,6.9448686873536882,4.2783153849147926,5.2781312957169941,0.88117930577600023,14.514801712561376,0.60606060606060608,75.25,12,99,6.338,15.619
  225,12.198541377078717,6.4473520286161383,3.7873548052015531,4.980919587563541,0.59854843461225449,14.514801712561376,0.63157894736842102,75.316666666666663,12,95,9.060,10.486
  226,14.48632290633388,6.0374502032948634,2.6589810082796159,5.4180467581667351,0.48374510122548042,14.514801712561376,0.65217391304347827,75.38333333333334,12,92,7.398,12.436
  227,13.624558656343474,7.2909892170997752,3.8588837216398684,5.4244986795492958,1.192074180194727,14.514801712561376,0.56603773584905659,75.416666666666671,12,106,6.505,16.296
  228,15.477252230481335,8.5264166641030439,6.1728816436159599,5.4791517758819426,1.8414593083495687,15.477252230481335,0.59405940594059403,75.599999999999994,12,101,6.029,16.752
  229,14.485644588615051,8.0492399844231937,8.6103079813360246,5.3675801952661848,1.1032209439666087,15.477252230481335,0.68181818181818177,75.216666666666669,12,88,8.020,10.973
  230,13.772044588615049,8.4784816010738737,12.244137632774876,5.3615344132243665,0.50558957413376227,15.477252230481335,0.66666666666666663,75.416666666666671,12,90,5.920,15.202
  231,13.333111255281716,7.0151475259825862,3.018463443053756,5.5646971826376479,0.65118647119452677,15.477252230481335,0.64516129032258063,75.950000000000003,12,93,6.054,15.363
  232,15.160044588615051,7.7843463441698315,3.9040121575584013,5.9377095416727794,1.1506625378959368,15.477252230481335,0.56603773584905659,76.299999999999997,12,106,7.612,13.926
  233,15.412541095440691,9.0080441830540146,11.925884012176418,6.1765546615976428,1.1781099405408708,15.477252230481335,0.68181818181818177,76.566666666666663,12,88,5.693,15.458
  234,12.681277112602061,6.9233878692240411,5.6279243935910275,5.2775995222800987,0.68182334832640079,15.477252230481335,0.61224489795918369,76.299999999999997,12,98,7.778,12.600
  235,15.023665355093392,9.8038768853886662,14.477923543593654,6.0188778020535763,1.3165412629446451,15.477252230481335,0.66666666666666663,76.349999999999994,12,90,5.877,15.314
  236,13.877512125724515,7.9556079372436832,7.9173156058219636,5.6157843272827783,1.0526998314658589,15.477252230481335,0.63829787234042556,76.183333333333337,12,94,5.653,16.629
  237,13.748641305149162,7.8425790416277428,9.6602946773444174,5.6579853927762906,0.87148732069661206,15.477252230481335,0.49586776859504134,77.066666666666663,12,121,6.655,18.182
  238,14.979841305149163,7.9611431749540333,4.6404221233254388,5.8698737723812409,1.5452683122350397,15.477252230481335,0.68181818181818177,77.933333333333337,12,88,5.805,15.159
  239,14.122641753805002,8.0199098437884455,12.670154288132338,5.9251745579300765,0.33378860391754084,15.477252230481335,0.69767441860465118,79.13333333333334,12,86,5.595,15.371
  240,13.810908420471671,6.9139781518568872,2.7227836412450839,5.659651162287588,-1.1088329975545643,15.477252230481335,0.65934065934065933,80.283333333333331,12,91,6.169,14.751
  241,14.798641753805004,8.2968488492534362,6.0520406179630442,5.8553211153373503,0.90334135769135915,15.477252230481335,0.59999999999999998,80.566666666666663,12,100,7.664,13.048
  242,12.341308420471671,5.510022184137247,2.742763202661866,4.8562402749575835,0.28817140405109842,15.477252230481335,0.66666666666666663,80.666666666666671,12,90,6.843,13.152
  243,13.218108420471669,6.8763984065966541,4.194962436646259,5.4787903795063109,-1.6483809236770228,15.477252230481335,0.68965517241379315,81.083333333333329,12,87,6.557,13.267
  244,12.972508420471669,6.2329368350452148,2.5346138715863704,5.3880541417300218,0.038609227568006221,15.477252230481335,0.59999999999999998,81.066666666666663,12,100,7.468,13.391
  245,13.523264160528264,6.689244190244815,2.1522772722053887,5.7321490280239011,0.39418618511145675,15.477252230481335,0.63157894736842102,80.566666666666663,12,95,8.087,11.748
  246,13.822730827194929,5.3702572803717468,2.6099264263838542,5.0681085623077617,-0.95656682749054345,15.477252230481335,0.59405940594059403,80.283333333333331,12,101,6.308,16.011
  247,14.174197493861595,6.4317672271978958,2.8539647940233208,5.6696179018840294,-0.086657454651544896,15.477252230481335,0.61224489795918369,80.450000000000003,12,98,7.232,13.551
  248,13.395138902138418,6.1476420895047648,2.6539300235514078,5.3985012131858756,-1.5384338946915117,15.477252230481335,0.73170731707317072,80.200000000000003,12,82,5.827,14.073
  249,12.95807223547175,6.2034592705701606,2.1292428415192068,5.4418840942012698,0.44611408702887845,15.477252230481335,0.53097345132743368,80.150000000000006,12,113,6.027,18.750
  250,12.728738902138417,5.743678577527799,2.2829990377761566,5.0626259801824665,0.67077612063810654,15.477252230481335,0.68965517241379315,79.783333333333331,12,87,5.789,15.029
hall_of_fame: |
  # The 10 best genomes of the run's champions.yaml (distinct), best first, each scored on the run's held-out food placements (its evaluation_seed, the same for every entry); animat genome --from-run DIR --rank K
  - {generation: 248, fitness: 15.303405568805083, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.668437610419065, 4.39837667442507]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}, {type: O, role: expansion, sign: +1, coords: [9.377676776701332, 1.001842339426827]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: T, sign: -1, coords: [7.903857941086974, 5.912708458599399]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 236, fitness: 15.299378792391181, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: P, sign: +1, coords: [2.531661411323138, 6.349150978984563]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 245, fitness: 15.293397493861594, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.431368202553527, 5.215852923963387]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.5133932422044998, 2.7200534356404233]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 239, fitness: 15.291441753805003, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [1.8355353688921336, 1.950800798966033]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.8352483205348173, 0.9625700365011786]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: D, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: -1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.5054467895078805, 0.7040291787601904]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: P, sign: +1, coords: [2.54816133832574, 6.00020469992135]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.6136257546646277, 6.599358007524208]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.912445080173884, 6.342145545539793]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.397450777875431, 9.144067380294638]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: T, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 237, fitness: 15.21770797181583, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.266293141992592, 5.31726373209419]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: T, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: -1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.509467502584726, 0.8577678937784137]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [2.9704758128983757, 7.635273100761281]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: +1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.093422737681976, 5.986207709238916]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.531661411323138, 6.349150978984563]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [1.5061230726250914, 1.0661005001746169]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [3.0758674853139834, 1.0338753929640603]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 235, fitness: 15.189798688426723, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [1.817665158112022, 2.9657616893474987]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [3.3098444395064637, 7.79861984057799]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: +1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.403210010502267, 6.299505413861425]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.531661411323138, 6.349150978984563]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [2.0070703742827845, 0.56292687015654]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 233, fitness: 15.060807762107357, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.266293141992592, 5.31726373209419]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [2.9704758128983757, 7.635273100761281]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: +1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.093422737681976, 5.986207709238916]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: +1, coords: [2.531661411323138, 6.349150978984563]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [3.0758674853139834, 1.0338753929640603]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: D, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 229, fitness: 15.059777921948385, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.2173605951280826, 2.174279677892582]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.138028287413269, 9.973835936333971]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: -1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [2.9704758128983757, 7.635273100761281]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.955726854185125, 8.765996768662433]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: +1, coords: [9.930024220437456, 1.9579107115394976]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.093422737681976, 5.986207709238916]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: P, sign: -1, coords: [2.531661411323138, 6.349150978984563]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: T, sign: +1, coords: [3.0758674853139834, 1.0338753929640603]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [8.113851521134988, 5.26765651004037]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 234, fitness: 15.051410445935394, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: +1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.310193437308742, 4.478977225581062]}, {type: T, sign: -1, coords: [0.5602154979440215, 2.885363635510396]}, {type: T, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.7691607579285009, 2.0665306774366297]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: +1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [8.961200673908422, 9.83757077672977]}, {type: T, sign: -1, coords: [9.890786368862642, 1.1006669599765386]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.67300933141234, 4.958275687070126]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: +1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [2.9704758128983757, 7.635273100761281]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: -1, coords: [9.973983826892102, 1.3575528416928035]}, {type: P, sign: +1, coords: [9.727357134458014, 0.8796569933107222]}, {type: T, sign: +1, coords: [8.369594220786382, 6.313339327177406]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: T, sign: +1, coords: [9.07879703468243, 9.571445472777109]}, {type: P, sign: +1, coords: [0.5658827867873129, 6.399788855460928]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: D, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: +1, coords: [2.353553846036471, 0.9182263216192734]}, {type: P, sign: +1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: +1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: D, sign: +1, coords: [2.3818512189735177, 2.3900473521066505]}, {type: T, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.920719714678027, 1.2452693358914446]}, {type: T, sign: +1, coords: [3.0758674853139834, 1.0338753929640603]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [7.175620572043025, 4.851149287315261]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.238104746775407, 1.4878378039142357]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
  - {generation: 212, fitness: 14.899893850807949, evaluation_seed: 1694774131115720907, genome: {format: animat-genome, version: 1, elements: [{type: I, role: food, sign: -1, coords: [9.935296515247598, 2.031462759316049]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.7691607579285009, 2.0665306774366297]}, {type: I, role: bias, sign: -1, coords: [2.4722313959467836, 4.293031395475433]}, {type: O, role: contraction, sign: -1, coords: [7.410469410382262, 5.217493371093001]}, {type: D, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: -1, coords: [3.009188782213276, 3.2741777272831722]}, {type: T, sign: -1, coords: [6.516571360937506, 6.951352680165848]}, {type: D, sign: +1, coords: [9.691656844288437, 6.8953260501970846]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: +1, coords: [8.961200673908422, 9.83757077672977]}, {type: T, sign: -1, coords: [9.823904039835533, 1.2117304352165947]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: -1, coords: [6.967616604872873, 9.079102720941744]}, {type: T, sign: +1, coords: [7.363176570741743, 4.186527197372846]}, {type: T, sign: +1, coords: [6.139086791318626, 5.493166938966825]}, {type: P, sign: -1, coords: [9.308873358296275, 5.691664435773916]}, {type: I, role: morphogen2, sign: +1, coords: [3.392755069365921, 6.885885817608224]}, {type: D, sign: +1, coords: [1.2110038271846708, 0.9012385843423598]}, {type: D, sign: -1, coords: [5.545070408853331, 0.45447770058537285]}, {type: P, sign: -1, coords: [4.205000306685879, 4.826873031920421]}, {type: P, sign: +1, coords: [2.9704758128983757, 7.635273100761281]}, {type: T, sign: +1, coords: [9.583379485800238, 0.9189395197506428]}, {type: I, role: morphogen1, sign: -1, coords: [8.691658290299163, 0.4924234884375678]}, {type: I, role: morphogen0, sign: -1, coords: [9.46671651340885, 9.71417464838679]}, {type: D, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [0.6622109355659344, 2.3984495601776334]}, {type: T, sign: +1, coords: [9.973983826892102, 1.3575528416928035]}, {type: P, sign: +1, coords: [9.703351678113165, 0.9856462939243799]}, {type: T, sign: +1, coords: [8.369594220786382, 6.313339327177406]}, {type: P, sign: -1, coords: [9.189917078807426, 9.783008742112196]}, {type: T, sign: -1, coords: [2.531661411323138, 6.349150978984563]}, {type: P, sign: -1, coords: [9.25024774588924, 9.52655091189518]}, {type: T, sign: +1, coords: [0.04896862623119702, 6.176258790599767]}, {type: O, role: expansion, sign: +1, coords: [9.963307267135104, 1.8954110280922862]}, {type: O, role: expansion, sign: +1, coords: [9.406712363063692, 0.2790123547086111]}, {type: T, sign: -1, coords: [5.528581111428359, 5.970973796741765]}, {type: O, role: expansion, sign: +1, coords: [9.02736012709991, 1.2179663469565962]}, {type: D, sign: -1, coords: [2.353553846036471, 0.9182263216192734]}, {type: T, sign: -1, coords: [2.2790272621296594, 1.1628269527835848]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.0225262427354598, 1.8851145325667589]}, {type: O, role: contraction, sign: -1, coords: [7.420486781915273, 5.037561136631154]}, {type: P, sign: -1, coords: [1.1340362796866583, 2.8970566545442282]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: -1, coords: [3.9247670838714988, 2.305248877812762]}, {type: P, sign: -1, coords: [2.2521930261964087, 3.099586825858508]}, {type: P, sign: +1, coords: [5.361983585503591, 7.28913198050906]}, {type: T, sign: +1, coords: [9.14980337457543, 7.27607629164744]}, {type: D, sign: +1, coords: [4.125557219902053, 6.976572830634754]}, {type: P, sign: -1, coords: [6.679201633513585, 7.434484105323307]}, {type: T, sign: +1, coords: [0.7299636409660107, 5.377897057144606]}, {type: D, sign: +1, coords: [2.487759435509963, 2.6911636899402183]}, {type: P, sign: -1, coords: [5.077547230513727, 9.573462918709524]}, {type: O, role: expansion, sign: +1, coords: [9.139195155653963, 1.3764449210298526]}, {type: D, sign: +1, coords: [3.0758674853139834, 1.0338753929640603]}, {type: O, role: contraction, sign: -1, coords: [7.489796976434934, 5.113118331116556]}, {type: D, sign: -1, coords: [1.9721224247514586, 9.960745853554558]}, {type: P, sign: -1, coords: [6.921191274101331, 9.46719292960549]}, {type: P, sign: -1, coords: [6.609133151263545, 8.959784480140408]}, {type: D, sign: +1, coords: [3.60740526139728, 3.357395911860226]}, {type: T, sign: -1, coords: [7.6453233593168175, 5.426663237204699]}, {type: D, sign: +1, coords: [8.91990414954505, 6.607756108411094]}, {type: I, role: morphogen2, sign: +1, coords: [3.956699557650276, 6.91962388891231]}, {type: D, sign: -1, coords: [7.175620572043025, 4.851149287315261]}, {type: P, sign: -1, coords: [3.449341619387708, 0.6398283849543724]}, {type: T, sign: +1, coords: [4.629865887154184, 0.10411216948386426]}, {type: T, sign: +1, coords: [5.752321227403665, 1.5142724742375016]}, {type: O, role: division, sign: +1, coords: [8.062466843202625, 6.1262441609894545]}, {type: O, role: rotate_left, sign: -1, coords: [4.4380263980575165, 1.3766054271471828]}]}}
checksum: 2ae0068ff2979fd2
