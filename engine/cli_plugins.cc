#include "engine/cli_plugins.h"

#include <set>

#include <fmt/format.h>

#include "genome/input_error.h"

namespace animat {
namespace {

PluginRegistry& registry() {
  static PluginRegistry r;
  static const bool loaded = (r.load(plugin_directories()), true);
  (void)loaded;
  return r;
}

void list(bool backends_only) {
  const PluginRegistry& r = registry();
  for (const PluginInfo& p : r.plugins()) {
    if (backends_only) {
      if (p.kind == ANIMAT_PLUGIN_BACKEND) fmt::print("{:8} {}\n", p.name, p.description);
      continue;
    }
    std::string keys;
    for (const std::string& k : p.config_keys) keys += (keys.empty() ? "" : ", ") + k;
    fmt::print("{:11} {:10} {}\n{:22} file: {}\n{:22} keys: {}\n", p.name, plugin_kind_name(p.kind),
               p.description, "", p.file.string(), "", keys.empty() ? "(none)" : keys);
  }
  for (const std::string& problem : r.problems()) fmt::print(stderr, "skipped {}\n", problem);
}

}  // namespace

const PluginRegistry& plugins_for(const Experiment& e) {
  PluginRegistry& r = registry();
  static std::set<std::filesystem::path> extra;
  std::vector<std::filesystem::path> dirs;
  for (const std::string& d : e.plugin_dirs)
    if (extra.insert(e.resolve(d)).second) dirs.push_back(e.resolve(d));
  r.load(dirs);
  return r;
}

void check_plugin_names(const Experiment& e) {
  const PluginRegistry& r = plugins_for(e);
  const auto check = [&](const std::string& key, animat_plugin_kind kind, const std::string& name) {
    try {
      r.require(kind, name);
    } catch (const InputError& err) {
      const std::string what = err.what();
      throw InputError(
          fmt::format("{}: {}: {}", e.location(key), key, what.substr(what.find(": ") + 2)));
    }
  };
  check("backend", ANIMAT_PLUGIN_BACKEND, e.backend);
  check("scene.controller", ANIMAT_PLUGIN_CONTROLLER, e.scene.controller);
  check("task", ANIMAT_PLUGIN_TASK, e.task);
  for (const std::string& b : e.crossval.backends)
    check("crossval.backends", ANIMAT_PLUGIN_BACKEND, b);
}

void add_plugins_commands(CLI::App& app) {
  app.add_subcommand("plugins",
                     "List the plugins found (name, kind, file, config keys) and any skipped")
      ->callback([] { list(false); });
  app.add_subcommand("backends", "List the physics backend plugins")->callback([] { list(true); });
}

}  // namespace animat
