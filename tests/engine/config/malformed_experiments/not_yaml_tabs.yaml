format: animat-experiment
version: 1
physics:
	spring_k: 1
