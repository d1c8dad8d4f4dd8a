format: animat-genome
version: 1
elements:
  - {type: O, sign: +1, coords: [1, 2]}
