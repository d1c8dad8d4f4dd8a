// Plugin "native" (backend): the native quadratic-drag spring solver (physics_native/).
#include "physics_native/native_backend.h"
#include "plugins/plugin_export.h"

namespace animat {
namespace {

std::unique_ptr<PhysicsBackend> make(const Experiment& e) {
  return std::make_unique<NativeBackend>(e.model.physics);
}

const char* const kKeys[] = {"physics.cell_mass", "physics.cell_radius",     "physics.spring_k",
                             "physics.spring_c",  "physics.drag_tangential", "physics.drag_normal",
                             "physics.dev_drag",  "physics.pressure_k",      "physics.integrator",
                             "physics.substeps",  "physics.drag_solve.*",    nullptr};

const animat_plugin_descriptor kNative{
    ANIMAT_PLUGIN_ABI_VERSION,
    "native",
    ANIMAT_PLUGIN_BACKEND,
    "native quadratic-drag spring solver: semi-implicit Euler with implicit coupled drag "
    "(default), velocity Verlet, RK4; double precision",
    kKeys,
    backend_api<&make>(),
    nullptr,
    nullptr};

}  // namespace
}  // namespace animat

extern "C" int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &animat::kNative);
}
