format: animat-experiment
version: 1
ga:
  crossover_share: 1.5
