format: animat-experiment
version: 1
development:
  morphogens:
    angles_deg: [1, 2]
