# Cross-validation scene: a fixed genome develops from one cell (2,000 steps), matures and swims
# under its GRN. The genome is random genome 1015 of seed 1 (`animat genome --random --seed 1
# --index 1015`), the farthest swimmer of the 50 that `--genomes 50` drew when viability (iii)
# counted over all of test 1 (its actuation fades before the end of test 1). Horizons 1-1,000
# compare development, 2,000 is maturation, 3,000 is after 1,000 steps of swimming.
# Run: build/animat crossval experiments/crossval_embryo.yaml
format: animat-experiment
version: 1
name: embryo
scene:
  start: zygote
  controller: grn
  genome: genomes/embryo_1015.yaml
crossval:
  horizons: [1, 10, 100, 1000, 2000, 3000]
  backends: [native, box2d]
