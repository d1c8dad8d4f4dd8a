physics:
  spring_k: 1
