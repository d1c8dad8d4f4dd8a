sessions:
  - from_generation: 0
    version: "0.1.0"
    commit: "cc4b290bd18c"
    dirty: true
    compiler: "GCC 12.2.0"
    build: "x86_64 Release, default flags, lane loops dispatched at run time"
    lanes: "x86-64-v4 (AVX-512)"
    host: "vm"
    threads: 1
    ranks: 1
    batch_lanes: 4
    started: "2026-12-25T03:15:29Z"
  - from_generation: 110
    version: "0.1.0"
    commit: "cc4b290bd18c"
    dirty: true
    compiler: "GCC 12.2.0"
    build: "x86_64 Release, default flags, lane loops dispatched at run time"
    lanes: "x86-64-v4 (AVX-512)"
    host: "vm"
    threads: 1
    ranks: 1
    batch_lanes: 4
    started: "2026-12-25T03:43:12Z"
  - from_generation: 250
    version: "0.1.0"
    commit: "a24f88c2e066"
    dirty: true
    compiler: "GCC 12.2.0"
    build: "x86_64 Release, default flags, lane loops dispatched at run time"
    lanes: "x86-64-v4 (AVX-512)"
    host: "vm"
    threads: 1
    ranks: 1
    batch_lanes: 4
    started: "2026-12-25T04:44:54Z"
