format: animat-experiment
version: 1
development:
  morphogens:
    angles_deg: [90, .nan, 330]
