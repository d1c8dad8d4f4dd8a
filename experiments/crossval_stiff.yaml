# Cross-validation scene: crossval_pulsating.yaml with springs 100x stiffer (k = 50 instead of
# 0.5). The stiff modes (omega ~ sqrt(k deg / m) ~ 17 per step) need small steps: the native
# semi-implicit Euler is stable for omega h < 2, so 32 sub-steps; Box2D solves its joints as
# soft constraints, stable at any step, with 32 Steps per step for the explicit drag, and 8 x 3
# iterations: at k = 50 the default 2 x 1 leaves 6 % of the body length at 100 steps against
# 3.4 % at 8 x 3 (the default springs need no more than 2 x 1).
# Run: build/animat crossval experiments/crossval_stiff.yaml
format: animat-experiment
version: 1
name: stiff
scene:
  start: body
  rows: [3, 3, 3, 2, 2, 1]
  row_spacing: 16
  controller: waveform
  waveform:
    period: 20
    rise_fraction: 0.15
    amplitude: 0.5
physics:
  spring_k: 50
  substeps: 32
  box2d:
    substeps: 32
    velocity_iterations: 8
    position_iterations: 3
crossval:
  horizons: [1, 10, 100, 1000]
  backends: [native, box2d]
