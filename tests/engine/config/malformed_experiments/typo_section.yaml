format: animat-experiment
version: 1
phyiscs:
  spring_k: 1
