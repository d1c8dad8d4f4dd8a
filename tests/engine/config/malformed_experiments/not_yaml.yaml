format: animat-experiment
version: 1
physics: [1, 2
