// A C++ plugin whose own extern "C" entry point lets an exception out, against the ABI's rule:
// the loader catches it and skips the file like any failed registration.
#include <stdexcept>

#include "plugins/animat_plugin.h"

extern "C" int animat_plugin_register(animat_registrar*) {
  throw std::runtime_error("raw entry throwing on purpose");
}
