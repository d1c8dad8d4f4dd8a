// Runtime dispatch of the vectorised loops (the solver's, the GRN step's, the Gabriel sieve's).
// run_lanes(f) runs f inside a function compiled for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) or
// the build's own target, whichever is the best the CPU has, so one binary runs the loops at
// the width of whatever x86-64 it lands on. `flatten` inlines what f calls, and GCC vectorises
// loops after inlining, so the loops inside are compiled for that target. Code written with
// vector-extension types, which GCC lowers per function before inlining, is instead included
// once per target inside `#pragma GCC target` regions (engine/topology/topology_gabriel.cc) and
// chosen by lane_target(). Nothing is contracted to an FMA and no loop sums across lanes, so
// every version gives the same bits.
#pragma once

#if defined(ANIMAT_DISPATCH) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ANIMAT_PER_TARGET 1
#else
#define ANIMAT_PER_TARGET 0
#endif

namespace animat {

enum class LaneTarget { kBuild, kV3, kV4 };

// The best target the CPU runs, at most the one the environment variable ANIMAT_LANE_TARGET
// names ("build", "v3" or "v4"; so that tests run every version on one machine). Read once; an
// unknown value is reported on stderr and ignored.
LaneTarget lane_target();

#if ANIMAT_PER_TARGET
template <class F>
__attribute__((target("arch=x86-64-v4"), flatten)) void run_lanes_v4(const F& f) {
  f();
}
template <class F>
__attribute__((target("arch=x86-64-v3"), flatten)) void run_lanes_v3(const F& f) {
  f();
}
template <class F>
__attribute__((flatten)) void run_lanes_build(const F& f) {
  f();
}
// f in the version for `target` (a caller that runs many loops chooses once: lane_target()).
template <class F>
void run_lanes(LaneTarget target, const F& f) {
  switch (target) {
    case LaneTarget::kV4:
      return run_lanes_v4(f);
    case LaneTarget::kV3:
      return run_lanes_v3(f);
    case LaneTarget::kBuild:
      return run_lanes_build(f);
  }
}
#else
template <class F>
void run_lanes(LaneTarget, const F& f) {
  f();
}
#endif
template <class F>
void run_lanes(const F& f) {
  run_lanes(lane_target(), f);
}

}  // namespace animat
