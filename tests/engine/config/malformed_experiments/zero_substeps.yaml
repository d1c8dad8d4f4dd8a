format: animat-experiment
version: 1
physics:
  substeps: 0
