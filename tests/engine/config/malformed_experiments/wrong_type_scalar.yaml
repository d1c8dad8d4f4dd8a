format: animat-experiment
version: 1
name: {a: 1}
