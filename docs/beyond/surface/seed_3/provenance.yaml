sessions:
  - from_generation: 0
    version: "0.1.0"
    commit: "a3240cff8d63"
    dirty: false
    compiler: "GCC 12.2.0"
    build: "x86_64 Release, default flags, lane loops dispatched at run time"
    lanes: "x86-64-v4 (AVX-512)"
    host: "vm"
    threads: 1
    ranks: 1
    batch_lanes: 4
    started: "2026-12-25T15:12:30Z"
    argv: ["/work/bg/animat_evolve", "evolve", "experiments/chemotaxis.yaml", "--seed", "3", "--threads", "1", "--set", "perturbation.sensing=surface", "--out", "runs/surface/seed_3"]
    ended: "2026-12-25T16:11:54Z"
    exit_status: 0
