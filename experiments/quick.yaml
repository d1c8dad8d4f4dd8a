# The embedded default experiment (`animat evolve` with no FILE): the first stage of
# experiments/chemotaxis.yaml in a few minutes on 2 cores. The same bodies (up to 12 cells),
# food 200-400 u away and viability (iii) over the end of test 1, with food tests of 5,000
# steps instead of 15,000, Eq. 1 uncapped with c_m 25, so that swimming in test 1 pays, and a
# body without a chamber not viable from generation 50 on: with seed 3, after 100 generations,
# its champion is a two-dimensional body that swims (the assay's verdict; chemotaxis takes the
# whole of chemotaxis.yaml, docs/reproduction.md).
format: animat-experiment
version: 1
name: quick
task: chemotaxis
seed: 3
development:
  steps: 600
  max_cells: 12
food:
  range: 600
tests:
  locomotion_steps: 2000
  settle_steps: 50
  actuation_window: 0.25
  food_steps: 5000
  food_angle_min_deg: 30
  food_angle_max_deg: 90
  food_distance_min: 200
  food_distance_max: 400
fitness:
  c_m: 25
  c_f: 400
  t_max: 5000
  s_r: 4
ga:
  population: 60
  tournament: 5
  elitism: 3
  crossover_share: 0.2
  max_generations: 100
  plateau_generations: 100
  seed_trials: 20000
  placements: generation
  chambers_from: 50
output:
  checkpoint_every: 10
