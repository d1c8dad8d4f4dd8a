#include "engine/cli/cli_plugins.h"

#include <set>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat {
namespace {

bool allow_plugin_dirs = false;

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
               p.description, "", p.built_in ? std::string("(built in)") : p.file.string(), "",
               keys.empty() ? "(none)" : keys);
  }
  for (const std::string& problem : r.problems()) fmt::print(stderr, "skipped {}\n", problem);
}

// Calls check(key, kind, name) for every plugin the experiment names.
template <typename Check>
void each_plugin_name(const Experiment& e, Check check) {
  check("backend", ANIMAT_PLUGIN_BACKEND, e.backend);
  check("scene.controller", ANIMAT_PLUGIN_CONTROLLER, e.scene.controller);
  check("task", ANIMAT_PLUGIN_TASK, e.task);
  for (const std::string& b : e.crossval.backends)
    check("crossval.backends", ANIMAT_PLUGIN_BACKEND, b);
}

// r.require(kind, name), its error located at the key.
void require_at(const PluginRegistry& r, const Experiment& e, const std::string& key,
                animat_plugin_kind kind, const std::string& name) {
  try {
    r.require(kind, name);
  } catch (const InputError& err) {
    const std::string what = err.what();
    throw InputError(
        fmt::format("{}: {}: {}", e.location(key), key, what.substr(what.find(": ") + 2)));
  }
}

}  // namespace

void add_allow_plugin_dirs_flag(CLI::App& cmd) {
  cmd.add_flag("--allow-plugin-dirs", allow_plugin_dirs,
               "load the plugin libraries of the experiment's plugin_dirs (runs their code)");
}

const PluginRegistry& plugins_for(const Experiment& e) {
  // plugin_dirs set by --set came from the command line itself.
  if (!e.plugin_dirs.empty() && !allow_plugin_dirs && e.location("plugin_dirs") != "--set")
    throw InputError(fmt::format(
        "{}: plugin_dirs: the experiment asks to load plugin libraries (run their code) from {}; "
        "give --allow-plugin-dirs to allow it",
        e.location("plugin_dirs"), e.resolve(e.plugin_dirs.front()).string()));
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
  each_plugin_name(e, [&](const std::string& key, animat_plugin_kind kind,
                          const std::string& name) { require_at(r, e, key, kind, name); });
}

std::vector<std::string> check_plugin_names_unloaded(const Experiment& e) {
  const PluginRegistry& r = registry();
  std::vector<std::string> unchecked;
  each_plugin_name(e,
                   [&](const std::string& key, animat_plugin_kind kind, const std::string& name) {
                     if (e.plugin_dirs.empty())
                       require_at(r, e, key, kind, name);
                     else if (!r.find(kind, name))
                       unchecked.push_back(fmt::format("{} '{}'", key, name));
                   });
  return unchecked;
}

void add_plugins_commands(CLI::App& app) {
  app.add_subcommand("plugins",
                     "List the plugins found (name, kind, file, config keys) and any skipped")
      ->callback([] { list(false); });
  app.add_subcommand("backends", "List the physics backend plugins")->callback([] { list(true); });
}

}  // namespace animat
