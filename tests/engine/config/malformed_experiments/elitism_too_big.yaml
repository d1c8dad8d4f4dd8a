format: animat-experiment
version: 1
ga:
  population: 10
  elitism: 10
