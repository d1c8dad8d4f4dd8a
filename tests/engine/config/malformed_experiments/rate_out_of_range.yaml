format: animat-experiment
version: 1
diffusion:
  rate: 0.9
