#include "plugins/plugin_config.h"

#include <algorithm>
#include <utility>
#include <variant>

#include <fmt/format.h>

namespace animat {
namespace {

// The last report of a plugin in this thread: plugins report while the host waits in the call.
thread_local std::string reported_key, reported_message;

template <typename... F>
struct Overload : F... {
  using F::operator()...;
};

}  // namespace

bool key_matches(std::string_view pattern, std::string_view key) {
  if (pattern.ends_with('*')) return key.starts_with(pattern.substr(0, pattern.size() - 1));
  return pattern == key;
}

PluginConfig::PluginConfig(const Experiment& e, std::vector<std::string> declared)
    : experiment_(e),
      schema_(experiment_schema(experiment_)),
      patterns_(std::move(declared)),
      config_{this, &get_number, &get_size, &get_number_at, &get_text, &key_at, &report} {
  for (const ConfigField& f : schema_.fields()) {
    const auto* en = std::get_if<EnumBinding>(&f.target);
    enum_names_.push_back(en ? en->names[en->get()] : std::string());
    if (std::any_of(patterns_.begin(), patterns_.end(),
                    [&](const std::string& p) { return key_matches(p, f.path); }))
      declared_.push_back(&f);
  }
}

const ConfigField* PluginConfig::field(const char* key) const {
  for (const ConfigField* f : declared_)
    if (f->path == key) return f;
  std::lock_guard lock(mutex_);
  if (undeclared_.empty()) undeclared_ = key ? key : "(null)";
  any_undeclared_ = true;
  return nullptr;
}

std::string PluginConfig::take_undeclared() const {
  if (!any_undeclared_.load(std::memory_order_relaxed)) return "";
  std::lock_guard lock(mutex_);
  any_undeclared_ = false;
  return std::exchange(undeclared_, std::string());
}

int PluginConfig::get_number(const animat_config* c, const char* key, double* value) {
  const ConfigField* f = static_cast<const PluginConfig*>(c->host)->field(key);
  if (!f) return 0;
  return std::visit(
      Overload{[&](double* d) { return *value = *d, 1; }, [&](int* i) { return *value = *i, 1; },
               [&](bool* b) { return *value = *b ? 1.0 : 0.0, 1; },
               [&](const EnumBinding& en) { return *value = en.get(), 1; },
               [](const auto&) { return 0; }},
      f->target);
}

int PluginConfig::get_size(const animat_config* c, const char* key) {
  const ConfigField* f = static_cast<const PluginConfig*>(c->host)->field(key);
  if (!f) return -1;
  return std::visit(
      Overload{[](std::vector<double>* v) { return static_cast<int>(v->size()); },
               [](std::vector<int>* v) { return static_cast<int>(v->size()); },
               [](std::vector<std::string>* v) { return static_cast<int>(v->size()); },
               [](std::span<double> v) { return static_cast<int>(v.size()); },
               [](const auto&) { return -1; }},
      f->target);
}

int PluginConfig::get_number_at(const animat_config* c, const char* key, int i, double* value) {
  const ConfigField* f = static_cast<const PluginConfig*>(c->host)->field(key);
  if (!f || i < 0) return 0;
  const auto at = [&](const auto& list) {
    if (static_cast<std::size_t>(i) >= list.size()) return 0;
    *value = list[static_cast<std::size_t>(i)];
    return 1;
  };
  return std::visit(
      Overload{[&](std::vector<double>* v) { return at(*v); },
               [&](std::vector<int>* v) { return at(*v); },
               [&](std::span<double> v) { return at(v); }, [](const auto&) { return 0; }},
      f->target);
}

const char* PluginConfig::get_text(const animat_config* c, const char* key, int i) {
  const auto* self = static_cast<const PluginConfig*>(c->host);
  const ConfigField* f = self->field(key);
  if (!f) return nullptr;
  const std::size_t index = static_cast<std::size_t>(f - self->schema_.fields().data());
  return std::visit(Overload{[&](std::string* s) { return i == -1 ? s->c_str() : nullptr; },
                             [&](std::vector<std::string>* v) {
                               return i >= 0 && static_cast<std::size_t>(i) < v->size()
                                          ? (*v)[static_cast<std::size_t>(i)].c_str()
                                          : nullptr;
                             },
                             [&](const EnumBinding&) {
                               return i == -1 ? self->enum_names_[index].c_str() : nullptr;
                             },
                             [](const auto&) -> const char* { return nullptr; }},
                    f->target);
}

const char* PluginConfig::key_at(const animat_config* c, int i) {
  const auto& fields = static_cast<const PluginConfig*>(c->host)->declared_;
  return i >= 0 && static_cast<std::size_t>(i) < fields.size()
             ? fields[static_cast<std::size_t>(i)]->path.c_str()
             : nullptr;
}

void PluginConfig::report(const animat_config*, const char* key, const char* message) {
  reported_key = key ? key : "";
  reported_message = message ? message : "(no reason given)";
}

std::string PluginConfig::take_report() const {
  std::string out;
  if (!reported_message.empty())
    out = reported_key.empty() ? reported_message
                               : fmt::format("{}: {}: {}", experiment_.location(reported_key),
                                             reported_key, reported_message);
  reported_key.clear();
  reported_message.clear();
  return out;
}

Experiment experiment_from_config(const animat_config* config) {
  Experiment e;
  ConfigSchema schema = experiment_schema(e);
  for (int i = 0; const char* key = config->key_at(config, i); ++i) {
    const ConfigField* found = nullptr;
    for (const ConfigField& f : schema.fields())
      if (f.path == key) found = &f;
    if (!found) throw ConfigKeyError(key, "not a key this plugin knows");
    const ConfigField& f = *found;
    const auto missing = [&] { throw ConfigKeyError(f.path, "the host does not give this key"); };
    const auto number = [&] {
      double v = 0;
      if (!config->get_number(config, key, &v)) missing();
      return v;
    };
    const auto numbers = [&](auto& list) {
      const int n = config->get_size(config, key);
      if (n < 0) missing();
      list.resize(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        double v = 0;
        if (!config->get_number_at(config, key, k, &v)) missing();
        list[static_cast<std::size_t>(k)] = static_cast<std::decay_t<decltype(list[0])>>(v);
      }
    };
    std::visit(
        Overload{
            [&](double* d) { *d = number(); }, [&](int* i) { *i = static_cast<int>(number()); },
            [&](bool* b) { *b = number() != 0; },
            [&](const EnumBinding& en) {
              const char* name = config->get_text(config, key, -1);
              if (!name) missing();
              for (std::size_t k = 0; k < en.names.size(); ++k)
                if (en.names[k] == name) return en.set(static_cast<int>(k));
              throw ConfigKeyError(f.path,
                                   fmt::format("'{}' is not a value this plugin knows", name));
            },
            [&](std::string* s) {
              const char* text = config->get_text(config, key, -1);
              if (!text) missing();
              *s = text;
            },
            [&](std::vector<std::string>* v) {
              const int n = config->get_size(config, key);
              if (n < 0) missing();
              v->clear();
              for (int k = 0; k < n; ++k) {
                const char* text = config->get_text(config, key, k);
                if (!text) missing();
                v->emplace_back(text);
              }
            },
            [&](std::vector<double>* v) { numbers(*v); }, [&](std::vector<int>* v) { numbers(*v); },
            [&](std::span<double> v) {
              std::vector<double> got;
              numbers(got);
              if (got.size() != v.size())
                throw ConfigKeyError(
                    f.path, fmt::format("{} elements, this plugin takes {}", got.size(), v.size()));
              std::copy(got.begin(), got.end(), v.begin());
            }},
        f.target);
  }
  return e;
}

}  // namespace animat
