#include "engine/cli_backends.h"

#include <fmt/format.h>

namespace animat {
namespace {

struct BackendEntry {
  const char* name;
  const char* description;
};

constexpr BackendEntry kBackends[] = {
    {"native",
     "native quadratic-drag spring solver: semi-implicit Euler with implicit coupled drag "
     "(default), "
     "velocity Verlet, RK4; double precision"},
    {"box2d",
     "Box2D 2.4.1: springs as b2DistanceJoint, shared drag and pressure laws as forces; float "
     "precision, explicit drag (needs ~16 sub-steps)"},
};

}  // namespace

void add_backends_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("backends", "List the physics backends");
  cmd->callback([] {
    for (const BackendEntry& b : kBackends) fmt::print("{:8} {}\n", b.name, b.description);
  });
}

}  // namespace animat
