format: animat-experiment
version: 1
development:
  reset_division_output: maybe
