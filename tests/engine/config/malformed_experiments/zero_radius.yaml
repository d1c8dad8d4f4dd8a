format: animat-experiment
version: 1
physics:
  cell_radius: 0
