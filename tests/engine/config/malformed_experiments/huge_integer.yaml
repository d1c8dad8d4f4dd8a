format: animat-experiment
version: 1
ga:
  max_generations: 1e30
