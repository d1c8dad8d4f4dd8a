// Runtime dispatch of the lane loops (the solver's, the Gabriel sieve's): a function marked
// ANIMAT_LANE_KERNEL is compiled
// for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and the build's own target, and the loader picks
// the best one the CPU has (GCC function multi-versioning), so one binary runs the lanes at
// the width of whatever x86-64 it lands on. `flatten` inlines what the function calls, so that
// the loops inside are compiled for the same target. The kernels are compiled without
// floating-point contraction (no FMA) and their lane loops hold no sums across lanes, so every
// version gives the same bits.
#pragma once

#if defined(ANIMAT_DISPATCH) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ANIMAT_PER_TARGET 1
#define ANIMAT_LANE_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten))
#else
#define ANIMAT_PER_TARGET 0
#define ANIMAT_LANE_KERNEL
#endif

namespace animat {

// Code written with vector-extension types (lowered per function before inlining, so
// target_clones on the caller does not reach its helpers) is instead compiled once per target
// in `#pragma GCC target` regions, and the best is chosen once by this.
enum class LaneTarget { kBuild, kV3, kV4 };

inline LaneTarget best_lane_target() {
#if ANIMAT_PER_TARGET
  if (__builtin_cpu_supports("x86-64-v4")) return LaneTarget::kV4;
  if (__builtin_cpu_supports("x86-64-v3")) return LaneTarget::kV3;
#endif
  return LaneTarget::kBuild;
}

}  // namespace animat
