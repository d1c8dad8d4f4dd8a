format: animat-experiment
version: 1
physics:
  integrator: leapfrog
