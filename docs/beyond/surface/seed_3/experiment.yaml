# animat experiment: every key, its [unit], meaning and (type)
format: animat-experiment
version: 1
name: chemotaxis  # name of the experiment, used in reports (text)
backend: native  # physics backend (animat backends lists them) (text)
task: chemotaxis  # task plugin: chemotaxis (test 1 + 4 food tests, Eq. 1), locomotion (text)
plugin_dirs: []  # more plugin directories (relative to this file) (list of names)
seed: 3  # the run's seed; every random number derives from it (integer)

# how the body starts and what drives it
scene:
  start: zygote  # zygote: develop from one cell; body: an adult body at once (zygote | body)
  body: ""  # animat-body file (relative to this file); empty: use rows (text)
  rows: [3, 3, 3, 2, 2, 1]  # [cells] cells per row along +x, each row centred on the x axis (list of integers)
  row_spacing: 16  # [u] distance between neighbouring cells of the rows body (number)
  controller: grn  # controller plugin: grn (the genome's GRN) or waveform (prescribed) (text)
  genome: ""  # animat-genome file (relative to this file) (text)
  waveform:
    period: 60  # [steps] period of the pulsation (number)
    rise_fraction: 0.5  # fraction of the period spent expanding; < 0.5 = fast expansion, slow contraction (number)
    amplitude: 1  # e - c swings between -amplitude and +amplitude (number)
    shape: ramp  # ramp: piecewise linear; sine: same timing, smooth (ramp | sine)
    phase: []  # [periods] phase per cell (cycled); empty: all in phase (list of numbers)

# physics of the body (docs/model.md sections 3-9)
physics:
  cell_mass: 1  # [mass] mass of a cell (number)
  cell_radius: 8  # [u] cell radius; a developing spring's rest length is 2 r (number)
  spring_k: 0.5  # [force / u] spring stiffness; stiffer holds shape but needs more sub-steps (number)
  spring_c: 0.2  # [force / (u/step)] spring damping along the edge (number)
  drag_tangential: 0.005  # [force / (u (u/step)^2)] d_T, fluid drag along outline edges [paper: d_N = 200 d_T] (number)
  drag_normal: 1  # [force / (u (u/step)^2)] d_N, fluid drag across outline edges; larger = more thrust, slower motion (number)
  dev_drag: 5  # [force / (u/step)^2] intracellular drag during development only (number)
  pressure_k: 0.5  # [force / u] chamber pressure per unit relative area deficit (number)
  actuation_max: 0.2  # A_max: L_rest = (1 + A_max (e1 + e2 - c1 - c2)) L0 [paper] (number)
  integrator: semi_implicit_euler  # native time integrator (semi_implicit_euler | velocity_verlet | rk4)
  substeps: 3  # native integration sub-steps per step (h = 1 / substeps) (integer)
  development_substeps: 6  # native integration sub-steps per step during development (integer)
  drag_solve:
    mode: coupled  # semi-implicit drag: cell_blocks (cheapest) or coupled (converges smoothly) (cell_blocks | coupled)
    tolerance: 1e-06  # no effect (the coupled drag solve is exact); kept for older files (number)
    max_iterations: 30  # no effect (the coupled drag solve is exact) (integer)
  # Box2D backend only
  box2d:
    meters_per_unit: 0.1  # [m / u] scale to Box2D metres, chosen for b2_linearSlop and b2_maxTranslation (number)
    velocity_iterations: 3  # Box2D velocity iterations per Step (integer)
    position_iterations: 0  # Box2D position iterations per Step (integer)
    substeps: 16  # Box2D Steps per step (drag is explicit there: needs more than native) (integer)

# gene regulatory network (docs/model.md section 2)
grn:
  affinity_max: 1  # largest |weight|, when two coordinate points coincide (number)
  affinity_distance: 2  # [coordinate units] distance beyond which affinity is 0; larger = denser networks (number)
  dt: 0.1  # [steps] GRN integration step; larger reacts faster, less smoothly (number)
  decay: 1  # [1 / time] spontaneous degradation rate lambda (number)
  tf_max: 1  # max concentration of a transcription factor [paper] (number)
  diffusive_max: 10  # max concentration of a diffusive product [paper] (number)
  output_max: 1  # max concentration of an output (number)

# growth from one cell (docs/model.md section 4)
development:
  steps: 600  # [steps] development steps before maturation (integer)
  max_cells: 12  # [cells] hard cell limit [paper: 32] (integer)
  division_threshold: 0.5  # a cell divides when its division output crosses this upward (number)
  reset_division_output: true  # reset mother's and daughter's division output to 0 after a division (true/false)
  daughter_distance: 8  # [u] where the daughter is placed along the orientation (< 2 r) (number)
  rotation_max_deg: 180  # [deg] the mother turns by this times (rotate_left - rotate_right) at division; at 180 saturated or equal outputs turn 0 or 180 deg, keeping a line a line (number)
  placement_jitter_deg: 0  # [deg] the daughter is placed off the mother's orientation by a seeded angle in +-this (0: on it) (number)
  jitter_seed: 0  # seed of the placement jitter (with the daughter's index; the same for every genome) (integer)
  morphogens:
    source_radius: 50  # [u] distance of the sources from the zygote (number)
    angles_deg: [90, 210, 330]  # [degrees] directions of the three sources (list of 3 numbers)
    range: 150  # [u] distance at which a morphogen reaches 0 (number)

diffusion:
  rate: 0.05  # [1 / step] D: flux D (c_j - c_i) per spring; stable while D * max degree < 0.5 (number)

food:
  range: 600  # [u] c_food = max(0, 1 - distance / range) [paper] (number)

# evaluation tests (docs/model.md section 10) and viability (section 11)
tests:
  locomotion_steps: 2000  # [steps] test 1: free swimming without food [paper] (integer)
  heading_window: 50  # [steps] the main axis is the direction of motion over these last steps [paper] (integer)
  settle_steps: 50  # [steps] viability (ii): no division in these last steps of development [paper] (integer)
  min_output_variation: 0.001  # viability (iii): some cell's expansion or contraction varies more than this (number)
  actuation_window: 0.25  # [of test 1] viability (iii) is checked over this last share of test 1 (1: all of it) (number)
  min_cells: 3  # [cells] viability: bodies with fewer cells are not viable (below 3 nothing swims) (integer)
  food_steps: 15000  # [steps] tests 2-5 end here at the latest [paper] (integer)
  food_angle_min_deg: 30  # [degrees] food at least this far off the main axis (number)
  food_angle_max_deg: 90  # [degrees] and at most this far [paper: 30-90] (number)
  food_distance_min: 200  # [u] food distance from the centre of mass, from (number)
  food_distance_max: 400  # [u] to [paper: 200-400] (number)
  food_radius: 8  # [u] reached when a cell's circle touches a particle this big (number)

# Eq. 1: f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max))
fitness:
  c_m: 50  # [u] displacement worth one test term (number)
  c_f: 400  # [u] [paper: 400] (number)
  t_max: 15000  # [steps] [paper: 15000] (number)
  s_r: 4  # weight of reaching food fast [paper: 4] (number)
  cap_locomotion: true  # chemotaxis task: d / c_m counts at most 1 + s_r, the worth of one reached food test (off: Eq. 1 [paper]) (true/false)

# bounds that stop an unstable simulation (non-viable individual)
guard:
  max_speed: 50  # [u/step] any cell faster than this (number)
  max_extent: 1000  # [u] any cell farther than this from the centre of mass (number)

# perturbations of the adult in the food tests (off by default): sensing, exchange, damage, noise
perturbation:
  sensing: surface  # which cells sense the food: all [paper], or only the outline cells of the adult (the others read 0 and learn of the food through diffusive products) (all | surface)
  exchange: true  # diffusive products move between cells along the springs (false: each cell keeps its own) (true/false)
  frozen_springs: 0  # [springs] this many springs, drawn from seed, keep the rest length they had at the end of test 1 (at most all) (integer)
  broken_springs: 0  # [springs] this many springs, drawn from seed, are removed at the end of test 1; a chamber with a broken wall holds no pressure (at most all) (integer)
  dead_cells: 0  # [cells] this many cells, drawn from seed, neither sense the food nor actuate; their mass and springs stay (at most all) (integer)
  seed: 0  # seed of the damaged springs and cells and of the noise (integer)
  sensor_noise: 0  # [of the signal] each cell's food signal times (1 + this x a standard normal), per cell and step, never below 0 (number)
  actuation_noise: 0  # [of e - c] this x a standard normal added to each cell's actuation e - c, per cell and step (number)
  impulse: 0  # [u/step] a push: every impulse_every steps of a food test each cell's velocity changes by this much, all in one direction drawn from seed (number)
  impulse_every: 1000  # [steps] steps between two pushes (integer)

# the generational GA (docs/model.md section 13)
ga:
  population: 60  # [individuals] individuals per generation [paper: 100] (integer)
  tournament: 5  # [individuals] tournament size [paper: 5] (integer)
  elitism: 3  # [individuals] best individuals copied unchanged [paper: 5] (integer)
  crossover_share: 0.2  # fraction of offspring made by crossover [paper: 0.2] (number)
  max_generations: 250  # [generations] stop here at the latest (integer)
  plateau_generations: 100  # [generations] stop when the best fitness has not risen for this many [paper: 500] (integer)
  seed_trials: 20000  # [genomes] random genomes tried to find the viable seed genome (integer)
  offspring_attempts: 20  # tries to replace a non-viable offspring (integer)
  no_lines_from: -1  # [generation] viability (iv) from this generation on (0: also the seed search): a body that grows a line (no chamber, every cell on one axis) is not viable; -1: never (integer)
  chambers_from: 100  # [generation] viability (iv) from this generation on (0: also the seed search): a body that grows no chamber (a line or a chain) is not viable; -1: never (integer)
  placements: generation  # food placements: generation (the same for all of a generation, elites re-evaluated, champion the best of the latest generation) or individual (each its own, elites keep their fitness, champion the best ever recorded) (individual | generation)
  mutation:
    p_duplication: 0.1  # per offspring: duplicate a segment (number)
    p_deletion: 0.1  # per offspring: delete a segment (number)
    segment_max: 4  # [elements] longest duplicated or deleted segment (integer)
    p_type: 0.01  # per element: P, T, D change type (number)
    p_sign: 0.01  # per element: the sign flips (number)
    p_coord: 0.02  # per element: coordinates take a Gaussian step (number)
    coord_sigma: 0.5  # [coordinate units] standard deviation of that step (number)
    crossover_points: 2  # cut points of multipoint crossover (integer)
    max_elements: 1000  # [elements] genomes never grow beyond this (integer)
  random_genome:
    units: 10  # regulatory units of a random genome (integer)
    p_diffusive: 0.2  # probability that a gene is D rather than T (number)

# work skipped when a scene does not need it (switch off to measure)
skips:
  prune_grn: true  # leave out GRN products that cannot reach an output (true/false)
  stop_at_food: true  # end a food test when the particle is reached (true/false)
  viability_early_out: true  # stop evaluating at the first failed viability check (true/false)
  actuation_precheck: true  # decide viability (iii) from the controller alone before test 1 (its inputs do not depend on the physics), so a body that never actuates is not simulated (true/false)
  reuse_topology: true  # in development, rebuild outline and backend scene only when the Gabriel graph changes (true/false)
  chambers_only_in_adult: true  # in development, walk only the outer face (outline), not the future chambers (true/false)
  silent_inputs: true  # leave inputs that are 0 in this phase (morphogens in the adult, food without a particle) out of the GRN's sums (true/false)
  diffusive_products_only: true  # diffuse only the diffusive products, none at all without any (off: every product, the others at rate 0) (true/false)
  box2d_point_masses: true  # Box2D cells are bodies without fixtures (off: circle fixtures that collide with nothing) (true/false)

# the run directory
output:
  checkpoint_every: 10  # [generations] generations between checkpoints (written atomically, the last two kept) (integer)

# animat crossval: the backends compared on this scene
crossval:
  horizons: [1, 10, 100, 1000]  # [steps] steps after the start at which the backends are compared (list of integers)
  backends: [native, box2d]  # backends compared; the first is the reference (list of names)
  perturbation: 1e-06  # [u] also run the reference from cells moved this much: the scene's sensitivity (0: off) (number)
  genomes_seed: 1  # seed of the random genomes of --genomes N (integer)
