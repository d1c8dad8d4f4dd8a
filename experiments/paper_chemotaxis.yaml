# The paper's setup (Joachimczak et al. 2013; docs/model.md sections 10-13): chemotaxis task, bodies of
# up to 32 cells grown in 2,000 steps, test 1 of 10,000 steps without food, four food tests of
# up to 15,000 steps with the particle 30-90 degrees off the main axis at 200-400 u, fitness of
# Eq. 1, a generational GA of 100 (tournament 5, elitism 5, 20 % crossover) stopped when the
# best fitness has been stable for 500 generations. Every other key keeps its default
# (`animat config --defaults`).
# Run: build/animat evolve experiments/paper_chemotaxis.yaml --out runs/paper
format: animat-experiment
version: 1
name: paper_chemotaxis
task: chemotaxis
backend: native
development:
  steps: 2000
  max_cells: 32
tests:
  locomotion_steps: 10000
  heading_window: 50
  settle_steps: 100
  food_steps: 15000
  food_angle_min_deg: 30
  food_angle_max_deg: 90
  food_distance_min: 200
  food_distance_max: 400
fitness:
  c_m: 80
  c_f: 400
  t_max: 15000
  s_r: 4
ga:
  population: 100
  tournament: 5
  elitism: 5
  crossover_share: 0.2
  max_generations: 3000
  plateau_generations: 500
output:
  checkpoint_every: 10
