// The CLI's plugin registry (loaded once from the plugin directories, plus an experiment's
// plugin_dirs), and `animat plugins` / `animat backends`, which list what it found.
#pragma once

#include <CLI/CLI.hpp>

#include "engine/experiment.h"
#include "plugins/plugin_registry.h"

namespace animat {

// The registry with the default plugin directories and those of `e` loaded.
const PluginRegistry& plugins_for(const Experiment& e);

// Every plugin the experiment names (backend, scene.controller, task, crossval.backends)
// exists, else InputError "FILE:LINE:COL: key: unknown ... (known: ...)".
void check_plugin_names(const Experiment& e);

void add_plugins_commands(CLI::App& app);

}  // namespace animat
