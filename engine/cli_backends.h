// `animat backends`: the physics backends this build offers (the plugin registry replaces the
// table once plugins land).
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_backends_command(CLI::App& app);

}  // namespace animat
