format: animat-genome
version: 1
elements:
  - {type: Q, sign: +1, coords: [1, 2]}
