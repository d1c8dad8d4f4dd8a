format: animat-genome
version: 1
elements:
  - {type: T, sign: 2, coords: [1, 2, 3]}
