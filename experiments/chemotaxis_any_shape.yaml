# experiments/chemotaxis.yaml without its shape rule (ga.chambers_from): every body shape is
# viable, lines included. The study of docs/reproduction.md's "without a shape rule" section and
# the shipped champions experiments/genomes/chemotactic_seed{2,6,9}.yaml were evolved under it.
# The paper's chemotaxis task at the paper's geometry, sized for 2 cores: bodies of up to 12
# cells (about 75-145 u long), food 200-400 u from the centre of mass (2-4 body lengths) and
# 30-90 degrees off the main axis, its signal fading to 0 at 600 u, food tests of 15,000 steps
# (the paper's). Eq. 1 with the first term capped at one reached test's worth
# (fitness.cap_locomotion), so that speed alone cannot outscore food, and viability (iii) over
# the last quarter of test 1. docs/reproduction.md has the pilots, the ten-seed study and the
# assay of its champions.
# Run: build/animat evolve experiments/chemotaxis_any_shape.yaml --seed S --out runs/chemotaxis_any_shape/seed_S
format: animat-experiment
version: 1
name: chemotaxis
task: chemotaxis
development:
  steps: 600
  max_cells: 12
food:
  range: 600
tests:
  locomotion_steps: 2000
  settle_steps: 50
  actuation_window: 0.25
  food_steps: 15000
  food_angle_min_deg: 30
  food_angle_max_deg: 90
  food_distance_min: 200
  food_distance_max: 400
fitness:
  c_m: 50
  c_f: 400
  t_max: 15000
  s_r: 4
  cap_locomotion: true
ga:
  population: 60
  tournament: 5
  elitism: 3
  crossover_share: 0.2
  max_generations: 250
  plateau_generations: 100
  seed_trials: 20000
  placements: generation
output:
  checkpoint_every: 10
