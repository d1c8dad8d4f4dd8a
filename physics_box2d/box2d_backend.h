// The Box2D 2.4.1 backend: cells are dynamic point-mass bodies, springs are b2DistanceJoints
// with the model's stiffness and damping, and fluid drag, developmental drag and chamber
// pressure come from the shared force laws, applied before every Box2D step. No Box2D type
// appears in this header.
#pragma once

#include <memory>

#include "engine/physics_backend.h"

namespace animat {

struct Box2dParams {
  // Box2D metres per model unit. Box2D's tolerances are tuned for bodies of 0.1-10 m
  // (b2_linearSlop = 0.005 m, b2_maxTranslation = 2 m per Step): at 0.1 a 100 u animat spans
  // 10 m and a cell may move up to 20 u per sub-step.
  double meters_per_unit = 0.1;
  int velocity_iterations = 8;  // Box2D solver iterations: more = stiffer joints, more cost
  int position_iterations = 3;
};

std::unique_ptr<PhysicsBackend> make_box2d_backend(const PhysicsParams& physics,
                                                   const Box2dParams& box2d = {});

}  // namespace animat
