# The embedded default experiment (`animat evolve` with no FILE): experiments/chemotaxis_small.yaml
# stopped after 123 generations, a few minutes on 2 cores. With seed 1 its champion swims (the
# assay's verdict: a pulsating body that covers several body lengths in test 1); chemotaxis
# takes the whole of chemotaxis_small.yaml (docs/reproduction.md). Bodies of up to 12 cells,
# food 60-100 u away, a population of 60.
format: animat-experiment
version: 1
name: quick
task: chemotaxis
seed: 1
development:
  steps: 600
  max_cells: 12
food:
  range: 150
tests:
  locomotion_steps: 2000
  settle_steps: 50
  food_steps: 3700
  food_angle_min_deg: 30
  food_angle_max_deg: 90
  food_distance_min: 60
  food_distance_max: 100
fitness:
  c_m: 25
  c_f: 100
  t_max: 3700
  s_r: 4
ga:
  population: 60
  tournament: 5
  elitism: 3
  crossover_share: 0.2
  max_generations: 123
  plateau_generations: 123
  seed_trials: 3000
  placements: generation
output:
  checkpoint_every: 10
