// The plugin registry, the engine's Components: the first-party parts built in
// (plugins/first_party.h), and the parts of plugin libraries (plugins/animat_plugin.h) found in
// the plugin directories and loaded with dlopen in sorted order (plugin_loader.cc). A file that
// fails (not a regular file, not a shared object, no entry point, another ABI version, a name
// already taken, a registration that fails or throws) is reported with its reason and skipped.
// A callback's failure value becomes an InputError naming the plugin (plugin_adapters.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/evaluation/components.h"
#include "plugins/animat_plugin.h"
#include "plugins/first_party.h"
#include "plugins/plugin_config.h"

namespace animat {

struct PluginInfo {
  std::string name;
  animat_plugin_kind kind = ANIMAT_PLUGIN_BACKEND;
  std::string description;
  std::vector<std::string> config_keys;
  std::filesystem::path file;  // empty for a part built in
  std::uint32_t abi_version = 0;
  const FirstPartyPart* built_in = nullptr;  // the part built in, or null for a plugin's
  // Copies of the table the plugin registered (the one of its kind; the others stay empty): the
  // host keeps nothing a plugin passes by pointer.
  animat_backend_api backend{};
  animat_controller_api controller{};
  animat_task_api task{};
};

const char* plugin_kind_name(animat_plugin_kind kind);

// The directories searched, in order: the executable's own folder (a build tree) and
// ../lib/animat beside it (an installed tree), then each entry of ANIMAT_PLUGIN_PATH
// (colon-separated), then `extra` (an experiment's plugin_dirs).
std::vector<std::filesystem::path> plugin_directories(
    const std::vector<std::filesystem::path>& extra = {});

class PluginRegistry final : public Components {
 public:
  // The first-party parts, no plugin loaded yet.
  PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads every *.so of the directories (sorted by name within each); missing ones are skipped,
  // and so is a file loaded before (the same folder named twice, a link to a loaded library).
  void load(const std::vector<std::filesystem::path>& directories);
  void load_file(const std::filesystem::path& file);

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<std::string>& problems() const { return problems_; }  // "FILE: reason"
  const PluginInfo* find(animat_plugin_kind kind, std::string_view name) const;
  // The plugin, or InputError naming the known ones of that kind.
  const PluginInfo& require(animat_plugin_kind kind, std::string_view name) const;

  // The experiment's parts: built-in ones called in-process, plugins' through their tables, each
  // plugin configured once with the keys it declares.
  std::unique_ptr<const Parts> parts(const Experiment& e) const override;

 private:
  static int add(animat_registrar* r, const animat_plugin_descriptor* d);
  std::vector<PluginInfo> plugins_;
  std::vector<std::string> problems_;
  std::set<std::pair<std::uintmax_t, std::uintmax_t>> seen_;  // device and inode of each file
  std::filesystem::path loading_;
  std::string refusal_;
};

}  // namespace animat
