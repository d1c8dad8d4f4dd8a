// Where the Python module gets its parts: one plugin registry for the process, loaded from the
// plugins/ folder of the animat package (the first-party plugins, copied there by the build and
// installed there), then ANIMAT_PLUGIN_PATH, then any folder given to animat.load_plugins.
#pragma once

#include <filesystem>
#include <shared_mutex>
#include <vector>

#include "engine/evaluation/components.h"
#include "plugins/plugin_registry.h"

namespace animat::python {

// The registry, with the default folders loaded on first use. Parts made from it refer to its
// entries: hold plugins_in_use() while they live.
const PluginRegistry& plugins();
std::shared_lock<std::shared_mutex> plugins_in_use();

// Loads the plugins of one more folder (once: a folder already loaded is passed over). Returns
// the plugins it added; throws InputError when the folder does not exist.
std::vector<const PluginInfo*> load_plugin_dir(const std::filesystem::path& dir);

// The registry's parts with the GRN made in-process, as `animat replay` makes them: a replay
// records the GRN's inputs and products, which the plugin ABI does not carry. The first-party
// GRN plugin computes the same, bit for bit.
const Components& components();

}  // namespace animat::python
