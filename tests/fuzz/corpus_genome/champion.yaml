format: animat-genome
version: 1
origin:
  experiment_hash: "0123456789abcdef"
  generation: "3"
elements:
  - {type: I, role: bias, sign: +1, coords: [1, 2]}
  - {type: P, sign: -1, coords: [1.5, 2]}
  - {type: T, sign: +1, coords: [2, 2]}
  - {type: O, role: expansion, sign: +1, coords: [2.5, 2]}
