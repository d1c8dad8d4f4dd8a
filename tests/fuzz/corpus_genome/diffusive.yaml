format: animat-genome
version: 1
elements:
  - {type: P, sign: +1, coords: [0, 0]}
  - {type: D, sign: -1, coords: [0.5, 0.5]}
  - {type: D, sign: +1, coords: [1e308, -1e-308]}
