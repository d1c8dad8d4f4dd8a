// The experiment across the plugin boundary (animat_config of plugins/animat_plugin.h), both
// ways and without loss: every key of the schema, numbers, texts, enumerations and lists.
#pragma once

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/config/experiment.h"
#include "plugins/animat_plugin.h"

namespace animat {

// Does a config key pattern ("physics.spring_k", "grn.*", "*") take this key?
bool key_matches(std::string_view pattern, std::string_view key);

// The host's side: the experiment's settings as one plugin reads them, the keys it declares
// (patterns as config_keys) and no other. Built once per run; the callbacks only read, so any
// number of threads may use one at once.
class PluginConfig {
 public:
  PluginConfig(const Experiment& e, std::vector<std::string> declared);
  PluginConfig(const PluginConfig&) = delete;  // the schema points into experiment_
  PluginConfig& operator=(const PluginConfig&) = delete;
  const animat_config* get() const { return &config_; }

  // What a plugin reported (animat_config::report) in this thread since the last call, as
  // "KEY: message" located in the experiment's file, or "" if nothing; then forgets it.
  std::string take_report() const;
  // The first key the plugin read without declaring it, or "" (then forgets it).
  std::string take_undeclared() const;

 private:
  const ConfigField* field(const char* key) const;  // null for a key not declared
  static int get_number(const animat_config* c, const char* key, double* value);
  static int get_size(const animat_config* c, const char* key);
  static int get_number_at(const animat_config* c, const char* key, int i, double* value);
  static const char* get_text(const animat_config* c, const char* key, int i);
  static const char* key_at(const animat_config* c, int i);
  static void report(const animat_config* c, const char* key, const char* message);

  Experiment experiment_;
  ConfigSchema schema_;
  std::vector<std::string> enum_names_;       // by field index: an enumeration's current name
  std::vector<const ConfigField*> declared_;  // the fields the patterns take, in schema order
  std::vector<std::string> patterns_;
  mutable std::mutex mutex_;
  mutable std::string undeclared_;
  mutable std::atomic<bool> any_undeclared_{false};
  animat_config config_;
};

// A key the plugin side cannot take: reported to the host with the key.
struct ConfigKeyError : std::runtime_error {
  ConfigKeyError(std::string key, const std::string& message)
      : std::runtime_error(message), key(std::move(key)) {}
  std::string key;
};

// The plugin's side: the experiment rebuilt from a config, every key the config gives read (the
// others keep their defaults). Throws ConfigKeyError for a key this schema does not have or a
// value it cannot take.
Experiment experiment_from_config(const animat_config* config);

}  // namespace animat
