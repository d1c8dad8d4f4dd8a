// A C++ plugin built with plugins/plugin_export.h whose registration throws: the generated entry
// point fails (returns non-zero) instead of letting the exception into the host.
#include <stdexcept>

#include "plugins/plugin_export.h"

namespace {

int add_nothing(animat_registrar*) {
  throw std::runtime_error("registration throwing on purpose");
}

}  // namespace

ANIMAT_PLUGIN_EXPORT_ENTRY(add_nothing)
