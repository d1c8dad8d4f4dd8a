format: animat-experiment
version: 1
ga:
  population: -5
