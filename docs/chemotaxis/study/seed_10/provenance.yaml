sessions:
  - from_generation: 0
    version: "0.1.0"
    commit: "0f03e901fd98"
    dirty: false
    compiler: "GCC 12.2.0"
    build: "x86_64 Release, default flags, lane loops dispatched at run time"
    lanes: "x86-64-v4 (AVX-512)"
    host: "vm"
    threads: 1
    ranks: 1
    batch_lanes: 4
    started: "2026-12-25T01:04:27Z"
