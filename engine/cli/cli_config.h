// `animat config --defaults` (the complete default experiment, every key with its unit and
// meaning) and `animat validate FILE` (exit 0 if the experiment is valid, else 2).
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_config_commands(CLI::App& app);

}  // namespace animat
