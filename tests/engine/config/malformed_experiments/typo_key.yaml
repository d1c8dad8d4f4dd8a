format: animat-experiment
version: 1
physics:
  spring_kk: 1
