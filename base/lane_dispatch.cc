#include "base/lane_dispatch.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace animat {
namespace {

LaneTarget best_supported() {
#if ANIMAT_PER_TARGET
  if (__builtin_cpu_supports("x86-64-v4")) return LaneTarget::kV4;
  if (__builtin_cpu_supports("x86-64-v3")) return LaneTarget::kV3;
#endif
  return LaneTarget::kBuild;
}

LaneTarget chosen() {
  const LaneTarget best = best_supported();
  const char* cap = std::getenv("ANIMAT_LANE_TARGET");
  if (!cap || !*cap) return best;
  LaneTarget wanted = best;
  if (std::strcmp(cap, "build") == 0)
    wanted = LaneTarget::kBuild;
  else if (std::strcmp(cap, "v3") == 0)
    wanted = LaneTarget::kV3;
  else if (std::strcmp(cap, "v4") == 0)
    wanted = LaneTarget::kV4;
  else {
    std::fprintf(stderr, "animat: note: ANIMAT_LANE_TARGET=%s is not build, v3 or v4; ignored\n",
                 cap);
    // Each plugin library holds its own copy of this code: with the value ignored here, and
    // removed, they choose as this one did without noting it again. The program's first call
    // comes from main, before any thread or plugin (its --version text).
    ::unsetenv("ANIMAT_LANE_TARGET");
  }
  return wanted < best ? wanted : best;
}

}  // namespace

LaneTarget lane_target() {
  static const LaneTarget target = chosen();
  return target;
}

}  // namespace animat
