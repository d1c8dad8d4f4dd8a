#include "python/module_parts.h"

#include <dlfcn.h>

#include <memory>
#include <mutex>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/evaluation/in_process_grn.h"

namespace animat::python {
namespace {

namespace fs = std::filesystem;

// The folder of the module's shared object (the animat package's), found through one of its
// symbols.
fs::path module_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&module_dir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : file.parent_path();
}

struct Registry {
  PluginRegistry registry;
  std::set<fs::path> loaded;
  std::shared_mutex mutex;  // loading (exclusive) against parts in use (shared)
};

// Loads `dir` unless it was.
void load_once(Registry& r, const fs::path& dir) {
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(dir, ec);
  if (r.loaded.insert(ec ? dir : key).second) r.registry.load({dir});
}

Registry& registry() {
  static Registry r;
  static const bool defaults = [] {
    std::vector<fs::path> dirs;
    // The first-party parts are built in. Plugins may lie in the package's plugins/; no other
    // folder of the module's is searched. plugin_directories() begins with the executable's
    // folder and ../lib/animat beside it: Python's here, which hold no plugins of ours.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec).parent_path();
    for (const fs::path& d : plugin_directories())
      if (d != exe && d != exe.parent_path() / "lib" / "animat") dirs.push_back(d);
    for (const fs::path& d : dirs) load_once(r, d);
    return true;
  }();
  (void)defaults;
  return r;
}

}  // namespace

const PluginRegistry& plugins() {
  return registry().registry;
}

std::shared_lock<std::shared_mutex> plugins_in_use() {
  return std::shared_lock(registry().mutex);
}

std::vector<const PluginInfo*> load_plugin_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("{}: no such folder", dir.string()));
  Registry& r = registry();
  const std::unique_lock lock(r.mutex);
  const std::size_t before = r.registry.plugins().size();
  load_once(r, dir);
  std::vector<const PluginInfo*> added;
  for (std::size_t k = before; k < r.registry.plugins().size(); ++k)
    added.push_back(&r.registry.plugins()[k]);
  return added;
}

const Components& components() {
  static const InProcessGrn c(plugins());
  return c;
}

}  // namespace animat::python
