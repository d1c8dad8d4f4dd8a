// Body topology, computed outside the backends: springs on the Gabriel graph of the cells,
// outline edges (fluid drag), and at maturation the chambers (pressure) and rest lengths L0.
#pragma once

#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"
#include "engine/topology/topology_faces.h"

namespace animat {

// Development, when the cells may have moved: recomputes the Gabriel graph into `springs`
// (work space) and, only if it differs from the scene's, the rest of the development topology.
// Returns whether the scene changed. While the graph is the same, the outline is too: straight
// edges that do not cross keep their order around every cell as the cells move.
bool update_development_topology(const BodyState& s, const PhysicsParams& p, BodyScene& scene,
                                 BodyFaces& faces, std::vector<Edge>& springs,
                                 bool walk_chambers = false);

// Development: springs of rest length 2 r, outline, no chambers. Reuses the storage of the
// scene and of `faces` (the face walk's work space), so it does not allocate once warm.
// `walk_chambers` walks the bounded faces too, into `faces` only: the cost that
// skips.chambers_only_in_adult saves, for measuring it.
void build_development_topology(const BodyState& s, const PhysicsParams& p, BodyScene& scene,
                                BodyFaces& faces, bool walk_chambers = false);

// Maturation: the same graph frozen, L0 = current spring lengths, chambers with their current
// areas as A0.
void build_adult_topology(const BodyState& s, BodyScene& scene, BodyFaces& faces);
void build_adult_topology(const BodyState& s, BodyScene& scene);

}  // namespace animat
