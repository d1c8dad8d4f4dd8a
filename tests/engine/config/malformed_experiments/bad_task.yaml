format: animat-experiment
version: 1
task: swimming
