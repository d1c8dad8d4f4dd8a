#include "engine/cli_backends.h"

#include <fmt/format.h>

#include "genome/input_error.h"
#include "physics_box2d/box2d_backend.h"
#include "physics_native/native_backend.h"

namespace animat {
namespace {

struct BackendEntry {
  const char* name;
  const char* description;
  std::unique_ptr<PhysicsBackend> (*make)(const PhysicsParams&);
};

constexpr BackendEntry kBackends[] = {
    {"native",
     "native quadratic-drag spring solver: semi-implicit Euler with implicit coupled drag "
     "(default), velocity Verlet, RK4; double precision",
     [](const PhysicsParams& p) -> std::unique_ptr<PhysicsBackend> {
       return std::make_unique<NativeBackend>(p);
     }},
    {"box2d",
     "Box2D 2.4.1: springs as b2DistanceJoint, shared drag and pressure laws as forces; float "
     "precision, explicit drag (physics.box2d.substeps, default 16)",
     [](const PhysicsParams& p) { return make_box2d_backend(p); }},
};

}  // namespace

void add_backends_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("backends", "List the physics backends");
  cmd->callback([] {
    for (const BackendEntry& b : kBackends) fmt::print("{:8} {}\n", b.name, b.description);
  });
}

std::unique_ptr<PhysicsBackend> make_backend(std::string_view name, const PhysicsParams& p) {
  std::string known;
  for (const BackendEntry& b : kBackends) {
    if (name == b.name) return b.make(p);
    known += (known.empty() ? "" : ", ") + std::string(b.name);
  }
  throw InputError(fmt::format("backend: unknown backend '{}' (known: {})", name, known));
}

}  // namespace animat
