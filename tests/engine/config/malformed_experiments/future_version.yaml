format: animat-experiment
version: 99
