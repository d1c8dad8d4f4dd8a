// Backend "native": the native quadratic-drag spring solver (physics_native/).
#include "physics_native/native_solver.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

std::unique_ptr<PhysicsBackend> make(const Experiment& e) {
  return std::make_unique<NativeSolver>(e.model.physics);
}

const char* const kKeys[] = {"physics.cell_mass",
                             "physics.spring_k",
                             "physics.spring_c",
                             "physics.drag_tangential",
                             "physics.drag_normal",
                             "physics.dev_drag",
                             "physics.pressure_k",
                             "physics.actuation_max",
                             "physics.integrator",
                             "physics.substeps",
                             "physics.development_substeps",
                             "physics.drag_solve.*",
                             nullptr};

const FirstPartyPart kParts[] = {
    {"native", ANIMAT_PLUGIN_BACKEND,
     "native quadratic-drag spring solver: semi-implicit Euler with implicit coupled drag "
     "(default), velocity Verlet, RK4; double precision",
     kKeys, &make}};

}  // namespace

std::span<const FirstPartyPart> native_parts() {
  return kParts;
}

}  // namespace animat
