// Body topology, computed outside the backends: springs on the Gabriel graph of the cells,
// outline edges (fluid drag), and at maturation the chambers (pressure) and rest lengths L0.
#pragma once

#include "engine/body_scene.h"
#include "engine/model_params.h"

namespace animat {

// Development: springs of rest length 2 r, outline, no chambers. Reuses the scene's storage.
void build_development_topology(const BodyState& s, const PhysicsParams& p, BodyScene& scene);

// Maturation: the same graph frozen, L0 = current spring lengths, chambers with their current
// areas as A0.
void build_adult_topology(const BodyState& s, BodyScene& scene);

}  // namespace animat
