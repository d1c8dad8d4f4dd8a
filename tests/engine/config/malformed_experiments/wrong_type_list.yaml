format: animat-experiment
version: 1
crossval:
  horizons: 100
