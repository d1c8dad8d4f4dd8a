format: animat-genome
version: 1
elements: []
