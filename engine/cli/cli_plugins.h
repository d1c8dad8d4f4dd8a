// The CLI's plugin registry (loaded once from the plugin directories, plus an experiment's
// plugin_dirs), and `animat plugins` / `animat backends`, which list what it found.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "plugins/plugin_registry.h"

namespace animat {

// Adds --allow-plugin-dirs to a command: the user's consent to load the plugin libraries that
// an experiment file's plugin_dirs name (code chosen by a file runs only with it).
void add_allow_plugin_dirs_flag(CLI::App& cmd);

// The registry with the default plugin directories and those of `e` loaded. Throws InputError
// "FILE:LINE:COL: plugin_dirs: ..." when a file gave plugin_dirs (not --set) and
// --allow-plugin-dirs was not given.
const PluginRegistry& plugins_for(const Experiment& e);

// Every plugin the experiment names (backend, scene.controller, task, crossval.backends)
// exists, else InputError "FILE:LINE:COL: key: unknown ... (known: ...)".
void check_plugin_names(const Experiment& e);

// The same without loading anything of plugin_dirs (`animat validate`): a name found in none
// of the default plugin directories is an error without plugin_dirs, else returned as
// "key 'name'" (it may come from there).
std::vector<std::string> check_plugin_names_unloaded(const Experiment& e);

void add_plugins_commands(CLI::App& app);

}  // namespace animat
