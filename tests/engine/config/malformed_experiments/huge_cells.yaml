format: animat-experiment
version: 1
development:
  max_cells: 1000000
