format: animat-genome
version: 7
elements: []
