format: animat-experiment
version: 1
ga: {}
ga: {}
