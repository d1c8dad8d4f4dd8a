// A plugin's C tables behind the engine's interfaces: its configuration, its physics world
// (PhysicsBackend) and its cell controller (CellController). A callback's failure value
// becomes an InputError naming the plugin and what it reported.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "engine/model/cell_controller.h"
#include "engine/model/physics_backend.h"
#include "plugins/animat_plugin.h"
#include "plugins/plugin_config.h"

namespace animat {

// What a plugin's configure made, released with the parts that made it. `what` names the
// plugin in errors ("backend 'name'").
class PluginConfigured {
 public:
  PluginConfigured(void* (*configure)(const animat_config*), void (*release)(void*),
                   std::shared_ptr<const PluginConfig> config, std::string what);
  ~PluginConfigured();
  PluginConfigured(const PluginConfigured&) = delete;
  PluginConfigured& operator=(const PluginConfigured&) = delete;
  const void* get() const { return self_; }
  const std::string& what() const { return what_; }

  // Throws InputError ("could not <verb>", with what the plugin reported) when failed is true,
  // or when the plugin read a key it does not declare.
  void check(bool failed, std::string_view verb) const;

 private:
  std::shared_ptr<const PluginConfig> config_;
  std::string what_;
  void (*release_)(void*) = nullptr;
  void* self_ = nullptr;
};

// A world behind a backend's table. The lanes' states are read back once a step, when first
// asked for. Without ANIMAT_BACKEND_LANES every lane is a world of its own.
std::unique_ptr<PhysicsBackend> make_plugin_backend(std::string name, const animat_backend_api& api,
                                                    std::shared_ptr<const PluginConfigured> cf,
                                                    double actuation_max);

std::unique_ptr<CellController> make_plugin_controller(const animat_controller_api& api,
                                                       std::shared_ptr<const PluginConfigured> cf,
                                                       void* self);

}  // namespace animat
