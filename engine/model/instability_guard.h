// Stops a simulation that has gone unstable, with the reason, before a NaN can reach a
// fitness: a non-finite position or velocity, a cell faster than max_speed, or a cell farther
// than max_extent from the centre of mass.
#pragma once

#include <optional>
#include <string>

#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"

namespace animat {

struct Instability {
  int step = 0;
  const char* quantity = "";  // "position", "velocity", "speed" or "extent"
  int cell = 0;
  double value = 0.0;

  std::string describe() const;
};

// No allocation: safe to call every step.
std::optional<Instability> check_stability(const StateView& s, const GuardParams& g, int step);

}  // namespace animat
