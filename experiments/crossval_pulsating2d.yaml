# Cross-validation and work-precision scene: the two-dimensional adult of genomes/embryo2d_2253.yaml
# (32 cells, 44 chambers, 130 x 64 u, grown under crossval_embryo2d.yaml and written by
# python/examples/grown_body.py) under the uniform pulsation of crossval_pulsating.yaml: chamber
# pressure and normal drag on an irregular evolved-size body.
# Run: build/animat crossval experiments/crossval_pulsating2d.yaml
#      build/animat bench precision --scene experiments/crossval_pulsating2d.yaml
format: animat-experiment
version: 1
name: pulsating2d
scene:
  start: body
  body: bodies/embryo2d_2253_adult.yaml
  controller: waveform
  waveform:
    period: 20
    rise_fraction: 0.15
    amplitude: 0.5
crossval:
  horizons: [1, 10, 100, 1000]
  backends: [native, box2d]
