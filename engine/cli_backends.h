// `animat backends`: the physics backends this build offers, and the factory that makes them
// by name (the plugin registry replaces the table once plugins land).
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string_view>

#include "engine/model_params.h"
#include "engine/physics_backend.h"

namespace animat {

void add_backends_command(CLI::App& app);

// Throws InputError naming the known backends for an unknown name.
std::unique_ptr<PhysicsBackend> make_backend(std::string_view name, const PhysicsParams& p);

}  // namespace animat
