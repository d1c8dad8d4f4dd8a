# The embedded default experiment (`animat evolve` with no FILE): the paper's chemotaxis task
# scaled down so that best fitness visibly rises within about a minute on 2 cores. Bodies of
# up to 16 cells, shortened development and tests, food closer, a population of 32.
format: animat-experiment
version: 1
name: quick
task: chemotaxis
seed: 1
development:
  steps: 600
  max_cells: 16
tests:
  locomotion_steps: 1000
  settle_steps: 50
  food_steps: 1500
  food_distance_min: 100
  food_distance_max: 200
fitness:
  c_m: 20
  c_f: 200
  t_max: 1500
ga:
  population: 32
  tournament: 3
  elitism: 2
  max_generations: 60
  plateau_generations: 30
  seed_trials: 2000
output:
  checkpoint_every: 5
