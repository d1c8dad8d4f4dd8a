# Cross-validation scene: a prescribed pulsating body, pointed at +x and blunt at -x (rows of
# 3, 3, 3, 2, 2, 1 cells, 69 u long), fast expansion / slow contraction, so it swims toward +x.
# Run: build/animat crossval experiments/crossval_pulsating.yaml
format: animat-experiment
version: 1
name: pulsating
scene:
  start: body
  rows: [3, 3, 3, 2, 2, 1]
  row_spacing: 16
  controller: waveform
  waveform:
    period: 20
    rise_fraction: 0.15
    amplitude: 0.5
crossval:
  horizons: [1, 10, 100, 1000]
  backends: [native, box2d]
