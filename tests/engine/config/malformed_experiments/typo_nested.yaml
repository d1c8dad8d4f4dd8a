format: animat-experiment
version: 1
ga:
  mutation:
    p_dupliction: 0.1
