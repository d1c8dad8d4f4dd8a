format: animat-experiment
version: 1
tests:
  food_angle_min_deg: 80
  food_angle_max_deg: 30
