format: animat-experiment
version: 1
physics:
  cell_mass: -1
