elements:
  - [P, 1, 2]
