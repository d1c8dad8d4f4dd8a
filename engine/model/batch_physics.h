// Many bodies of one adult topology stepped together: the lanes of a batch (docs/batching.md).
// The four food tests of an individual start from one snapshot with the same springs, outline
// and chambers, so a backend can run them side by side, the lane index innermost in memory. A
// lane's result does not depend on how many lanes the batch has or what the others hold, to
// the bit: a batch of one lane is the sequential evaluation.
#pragma once

#include <span>

#include "engine/model/body_scene.h"

namespace animat {

class BatchPhysics {
 public:
  virtual ~BatchPhysics() = default;
  virtual int lanes() const = 0;

  // What PhysicsBackend's functions of the same names do, for one lane. No allocation.
  virtual void set_state(int lane, const BodyState& state) = 0;
  virtual void set_rest_lengths(int lane, std::span<const double> rest) = 0;
  virtual void set_actuation(int lane, std::span<const double> act) = 0;
  // One simulation step of every lane not retired.
  virtual void step() = 0;
  virtual const BodyState& state(int lane) const = 0;
  // The lane is done (its food reached, or its guard stopped it): it is no longer stepped and
  // its state stays as it is. Once few lanes are left the others are packed closer, so a
  // retired lane costs nothing.
  virtual void retire(int lane) = 0;
};

}  // namespace animat
