// Runtime dispatch of the batch's lane loops: a function marked ANIMAT_LANE_KERNEL is compiled
// for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and the build's own target, and the loader picks
// the best one the CPU has (GCC function multi-versioning), so one binary runs the lanes at
// the width of whatever x86-64 it lands on. `flatten` inlines what the function calls, so that
// the loops inside are compiled for the same target. The kernels are compiled without
// floating-point contraction (no FMA) and their lane loops hold no sums across lanes, so every
// version gives the same bits.
#pragma once

#if defined(ANIMAT_DISPATCH) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ANIMAT_LANE_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten))
#else
#define ANIMAT_LANE_KERNEL
#endif
