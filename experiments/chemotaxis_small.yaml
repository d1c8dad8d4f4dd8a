# The paper's chemotaxis task (Eq. 1, test 1 and four food tests, the paper's GA) scaled so that
# a run takes minutes on 2 cores and a swimmer can reach the food: a body at the calibrated
# speed (about 0.036 u per step) covers 133 u in a food test, 1.33 times the farthest particle
# (the paper: 15,000 steps, 400 u, 1.35 times). Bodies of up to 12 cells, food 60-100 u from
# the centre of mass, its signal fading to 0 at 150 u. docs/reproduction.md has the protocol.
# Its food lies within one body length, so a body reaches it by spinning or stretching; the
# study at the paper's distances is experiments/chemotaxis.yaml. Kept with the settings its
# ten-seed study was evolved under (4 sub-steps, viability (iii) over all of test 1), so that
# genomes/spinner_seed8.yaml replays as evolved.
# Run: build/animat evolve experiments/chemotaxis_small.yaml --seed S --out runs/small/seed_S
format: animat-experiment
version: 1
name: chemotaxis_small
task: chemotaxis
physics:
  substeps: 4
  development_substeps: 4
development:
  steps: 600
  max_cells: 12
food:
  range: 150
tests:
  locomotion_steps: 2000
  settle_steps: 50
  actuation_window: 1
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
  max_generations: 250
  plateau_generations: 250
  seed_trials: 3000
  placements: generation
output:
  checkpoint_every: 10
