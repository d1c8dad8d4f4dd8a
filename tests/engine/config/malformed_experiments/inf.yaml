format: animat-experiment
version: 1
guard:
  max_speed: .inf
