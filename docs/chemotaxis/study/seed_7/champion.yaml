# animat genome: one element a line (types P T D I O)
format: animat-genome
version: 1
origin:
  experiment_hash: "a917833f9378b4fa"
  generation: "498"
  fitness: "5.3195584031280312"
  seed: "7"
  evaluation_seed: "3088081497563617804"
  program: "animat 0.1.0 (commit cc4b290bd18c, uncommitted changes)"
  build: "x86_64 Release, default flags, lane loops dispatched at run time"
  lanes: "x86-64-v4 (AVX-512)"
  host: "vm"
  threads: "1"
  ranks: "1"
  batch_lanes: "4"
  started: "2026-12-25T03:45:48Z"
elements:
  - {type: P, sign: -1, coords: [3.948837650961276, 8.72885179186595]}
  - {type: D, sign: +1, coords: [9.575898760300909, 5.207890146441279]}
  - {type: D, sign: -1, coords: [4.383110746587555, 1.529480214913067]}
  - {type: D, sign: -1, coords: [2.0109473285014587, 4.31539916658143]}
  - {type: P, sign: -1, coords: [0.06563615660548905, 7.6021522063210245]}
  - {type: D, sign: -1, coords: [8.886578298744308, 6.849394186978523]}
  - {type: D, sign: +1, coords: [4.27075312249095, 2.610902600325971]}
  - {type: P, sign: +1, coords: [1.866303317929634, 3.037788569882132]}
  - {type: O, role: contraction, sign: +1, coords: [3.022087207047998, 9.46679902790586]}
  - {type: O, role: contraction, sign: +1, coords: [2.4289832467983787, 7.977255500665162]}
  - {type: P, sign: +1, coords: [1.121300350829706, 7.907030224271185]}
  - {type: T, sign: -1, coords: [2.062118267911203, 2.140440833524306]}
  - {type: P, sign: -1, coords: [6.871081464728781, 5.021867307112573]}
  - {type: T, sign: -1, coords: [1.177166213614601, 8.916290336339626]}
  - {type: D, sign: +1, coords: [0.5847966835818252, 5.0410845515094005]}
  - {type: P, sign: -1, coords: [2.5133880866672484, 9.347923957823799]}
  - {type: D, sign: -1, coords: [2.827993700500376, 3.7837978647989146]}
  - {type: T, sign: -1, coords: [0.0027714892034167438, 8.826488767692712]}
  - {type: D, sign: -1, coords: [4.2915954454994685, 9.95917559642493]}
  - {type: P, sign: +1, coords: [1.085208733557334, 2.1509610367387695]}
  - {type: D, sign: -1, coords: [1.3484088968553851, 2.364691308625637]}
  - {type: O, role: contraction, sign: +1, coords: [1.9204303270505168, 9.392247238178589]}
  - {type: T, sign: -1, coords: [2.566371472127325, 0.6542721905061626]}
  - {type: D, sign: +1, coords: [2.666846826465393, 6.373704907151063]}
  - {type: D, sign: -1, coords: [9.438829358788226, 6.997512287539029]}
  - {type: D, sign: -1, coords: [2.342524546070891, 3.4384325954223063]}
  - {type: D, sign: -1, coords: [3.0190935117654725, 1.5634816711129491]}
  - {type: P, sign: -1, coords: [8.142034263384433, 1.2634036294287658]}
  - {type: D, sign: -1, coords: [3.810612060370093, 1.9971823166936873]}
  - {type: T, sign: -1, coords: [2.5462709523873186, 1.0790200762402633]}
  - {type: P, sign: -1, coords: [8.877327435009724, 9.375410172639887]}
  - {type: T, sign: -1, coords: [1.4516486840884557, 4.130006103080366]}
  - {type: P, sign: +1, coords: [3.4914182727428273, 6.867159283493213]}
  - {type: D, sign: +1, coords: [0.009040709206651787, 3.401147081932068]}
  - {type: P, sign: +1, coords: [6.736717246401027, 2.6483369411519555]}
  - {type: D, sign: +1, coords: [9.525566942244945, 7.959094184582515]}
  - {type: T, sign: -1, coords: [0.517477354474351, 8.42806641805582]}
  - {type: P, sign: -1, coords: [2.5133880866672484, 9.347923957823799]}
  - {type: D, sign: -1, coords: [2.827993700500376, 3.7837978647989146]}
  - {type: T, sign: +1, coords: [0.0027714892034167438, 8.826488767692712]}
  - {type: T, sign: -1, coords: [4.016359733619863, 9.82007399468962]}
  - {type: D, sign: -1, coords: [5.827446210248554, 0.14642301537134017]}
  - {type: I, role: morphogen0, sign: +1, coords: [5.001311600758708, 2.646542009735788]}
  - {type: P, sign: +1, coords: [0.8118777077212322, 5.824513414334614]}
  - {type: P, sign: -1, coords: [2.811930620143189, 1.8355634008209418]}
  - {type: T, sign: -1, coords: [3.6175544073630403, 9.32547982625551]}
  - {type: I, role: morphogen1, sign: -1, coords: [9.058984242228032, 1.90033949503986]}
  - {type: I, role: food, sign: +1, coords: [5.510799261390795, 1.6570279781810366]}
  - {type: P, sign: -1, coords: [2.0787858264847956, 3.9952600055450946]}
  - {type: D, sign: -1, coords: [0.7078198615878517, 5.1982492274995185]}
  - {type: O, role: rotate_right, sign: +1, coords: [7.258544902501359, 1.3311471796453662]}
  - {type: O, role: contraction, sign: +1, coords: [2.9511030922859716, 9.684382636834119]}
  - {type: O, role: contraction, sign: -1, coords: [1.7108631896529978, 8.292107922375811]}
  - {type: O, role: contraction, sign: +1, coords: [3.195583281872275, 9.786103186029413]}
  - {type: O, role: division, sign: -1, coords: [0.5714083391657994, 9.498408325459902]}
  - {type: O, role: rotate_right, sign: -1, coords: [7.561945690519129, 2.914080613649344]}
  - {type: O, role: contraction, sign: +1, coords: [3.1369850157770522, 9.550866405531085]}
  - {type: O, role: rotate_left, sign: -1, coords: [2.964573956074241, 1.237720629411001]}
  - {type: O, role: expansion, sign: +1, coords: [7.717240898149635, 5.62847163956121]}
  - {type: T, sign: +1, coords: [0.429059426283938, 4.889399281779621]}
  - {type: I, role: morphogen1, sign: -1, coords: [8.654360515927436, 1.749299592401115]}
  - {type: O, role: expansion, sign: +1, coords: [5.147239401957186, 8.881006532577736]}
  - {type: P, sign: +1, coords: [1.212681847917541, 5.0499322840272765]}
  - {type: P, sign: +1, coords: [1.3474910830072713, 4.533109591903624]}
  - {type: T, sign: +1, coords: [7.6097458498523745, 0.13257522453908877]}
  - {type: O, role: expansion, sign: -1, coords: [5.615191798765734, 9.266912607746221]}
  - {type: P, sign: -1, coords: [2.141610211254638, 3.8186372553021624]}
  - {type: P, sign: -1, coords: [1.5742937814343299, 4.831266031571038]}
  - {type: P, sign: +1, coords: [2.6057097792816935, 5.176507512948569]}
  - {type: P, sign: -1, coords: [2.6724328561765844, 9.780092121380399]}
  - {type: P, sign: +1, coords: [9.446296055625155, 0.10913934344661291]}
  - {type: T, sign: +1, coords: [2.4152425983142924, 9.529007287708982]}
  - {type: O, role: contraction, sign: +1, coords: [2.864783904867294, 9.512724696907254]}
  - {type: O, role: contraction, sign: +1, coords: [3.020413256916193, 9.835180848721265]}
  - {type: O, role: contraction, sign: +1, coords: [1.9055446960758127, 9.705998175634829]}
  - {type: O, role: division, sign: -1, coords: [0.7066965758312655, 9.760902462659619]}
  - {type: P, sign: -1, coords: [1.0935202719249792, 7.280187649263956]}
  - {type: D, sign: -1, coords: [1.880341593670135, 1.395148640372612]}
  - {type: D, sign: -1, coords: [6.530547872726572, 5.530420469563323]}
  - {type: O, role: contraction, sign: -1, coords: [2.5169140554147513, 8.802520290533561]}
  - {type: D, sign: +1, coords: [0.9552521462625216, 7.165686377610392]}
  - {type: D, sign: -1, coords: [1.795177190180905, 0.5052171666003953]}
  - {type: P, sign: +1, coords: [1.499114430604945, 9.46724674497299]}
