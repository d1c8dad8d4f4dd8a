#include "plugins/builtin_components.h"

#include <fmt/format.h>

#include "genome/input_error.h"
#include "physics_box2d/box2d_backend.h"
#include "physics_native/native_backend.h"

namespace animat {

const Components& builtin_components() {
  static const BuiltinComponents c(
      [](std::string_view name, const PhysicsParams& p) -> std::unique_ptr<PhysicsBackend> {
        if (name == "native") return std::make_unique<NativeBackend>(p);
        if (name == "box2d") return make_box2d_backend(p);
        throw InputError(fmt::format("backend: unknown backend '{}' (known: native, box2d)", name));
      });
  return c;
}

}  // namespace animat
