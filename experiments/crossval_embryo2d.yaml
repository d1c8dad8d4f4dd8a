# Cross-validation scene: the two-dimensional embryo beside the line of crossval_embryo.yaml. A
# fixed genome develops from one cell (2,000 steps) into 32 cells with 44 chambers (130 x 64 u),
# matures and actuates under its GRN: chamber pressure and normal drag at work. The genome is
# random genome 2253 of seed 1 (`animat genome --random --seed 1 --index 2253`), of the first
# 5,000 of that seed the farthest swimmer (3 u in 10,000 steps of test 1) among the viable ones
# that grow 32 cells with chambers under paper_chemotaxis.yaml. Horizons 1-1,000 compare
# development, 2,000 is maturation, 3,000 is after 1,000 steps of actuation.
# Run: build/animat crossval experiments/crossval_embryo2d.yaml
format: animat-experiment
version: 1
name: embryo2d
scene:
  start: zygote
  controller: grn
  genome: genomes/embryo2d_2253.yaml
crossval:
  horizons: [1, 10, 100, 1000, 2000, 3000]
  backends: [native, box2d]
