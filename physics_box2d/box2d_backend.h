// The Box2D 2.4.1 backend: cells are dynamic point-mass bodies, springs are b2DistanceJoints
// with the model's stiffness and damping, and fluid drag, developmental drag and chamber
// pressure come from the shared force laws, applied before every Box2D step. No Box2D type
// appears in this header.
#pragma once

#include <memory>

#include "engine/model/physics_backend.h"

namespace animat {

// Reads its settings from physics.box2d (sub-steps, scale, solver iterations). point_masses:
// cells as bodies without fixtures (skips.box2d_point_masses).
std::unique_ptr<PhysicsBackend> make_box2d_backend(const PhysicsParams& physics,
                                                   bool point_masses = true);

}  // namespace animat
