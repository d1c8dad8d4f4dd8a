// Backend "box2d": Box2D 2.4.1 distance joints with the shared drag and pressure laws
// (physics_box2d/).
#include "physics_box2d/box2d_backend.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

std::unique_ptr<PhysicsBackend> make(const Experiment& e) {
  return make_box2d_backend(e.model.physics, e.model.skips.box2d_point_masses);
}

const char* const kKeys[] = {
    "physics.cell_mass", "physics.cell_radius",      "physics.spring_k",
    "physics.spring_c",  "physics.drag_tangential",  "physics.drag_normal",
    "physics.dev_drag",  "physics.pressure_k",       "physics.actuation_max",
    "physics.box2d.*",   "skips.box2d_point_masses", nullptr};

const FirstPartyPart kParts[] = {
    {"box2d", ANIMAT_PLUGIN_BACKEND,
     "Box2D 2.4.1: springs as b2DistanceJoint, shared drag and pressure laws as forces; float "
     "precision, explicit drag (physics.box2d.substeps, default 16)",
     kKeys, &make}};

}  // namespace

std::span<const FirstPartyPart> box2d_parts() {
  return kParts;
}

}  // namespace animat
