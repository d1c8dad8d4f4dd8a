format: animat-genome
version: 1
