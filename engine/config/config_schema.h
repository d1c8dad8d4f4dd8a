// A strict, self-describing binding between YAML keys and config fields: every key of an
// experiment has a dotted path, a unit, a meaning, a type and a range. The same table reads a
// file (unknown keys get the nearest valid name, wrong types and out-of-range values name the
// key and its line:column) and prints the defaults (`animat config --defaults`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "base/yaml_reader.h"

namespace animat {

// An enumeration field: its names, in the order of the enum's values.
struct EnumBinding {
  std::vector<std::string> names;
  std::function<int()> get;
  std::function<void(int)> set;
};

// std::span<double>: a list of exactly that many numbers (a fixed-size array).
using FieldTarget =
    std::variant<double*, int*, bool*, std::string*, std::vector<double>*, std::vector<int>*,
                 std::vector<std::string>*, std::span<double>, EnumBinding>;

struct ConfigField {
  std::string path;     // dotted key, e.g. "physics.spring_k"
  std::string unit;     // "u", "steps", "force / u", "" when dimensionless
  std::string meaning;  // one line: what it does and the trade-off of changing it
  FieldTarget target;
  double min = -1e300;  // inclusive range of numbers and of list elements
  double max = 1e300;
  // A key added after files were written: the value those files mean by leaving it out. At that
  // value the key is left out of the values (what content hashes are taken of), so a file
  // written before the key existed keeps its hash. Empty: always written.
  std::string omitted_at;
};

// A field's value as the YAML text of a key.
std::string value_text(const FieldTarget& t);

class ConfigSchema {
 public:
  // Documents a section header (printed above its keys).
  void section(std::string path, std::string meaning);
  void add(ConfigField field);

  // Reads every key of `root` (a mapping) into the bound fields. Keys outside the schema,
  // duplicate keys, wrong types and out-of-range values throw InputError naming the key path.
  // `skip` lists top-level keys handled elsewhere (e.g. format, version).
  // `where`, if given, receives "SOURCE:LINE:COL" of every key read, by dotted path.
  void read(const YAML::Node& root, const YamlReader& rd, const std::vector<std::string>& skip,
            std::map<std::string, std::string>* where = nullptr) const;

  // One `dotted.key=value` assignment (a command-line override); the value is read as YAML.
  // Throws InputError "SOURCE: key: problem" (unknown keys get the nearest valid name).
  void assign(std::string_view assignment, std::string_view source) const;

  // The whole configuration as YAML, every key with its unit and meaning as a comment (or the
  // values alone: what does not change when a description is reworded, less the keys added
  // later that hold the value older files mean).
  std::string to_yaml(bool comments = true) const;

  const std::vector<ConfigField>& fields() const { return fields_; }

 private:
  void read_map(const YAML::Node& map, const std::string& prefix, const YamlReader& rd,
                const std::vector<std::string>& skip,
                std::map<std::string, std::string>* where) const;
  void read_value(const ConfigField& f, const YAML::Node& n, const YamlReader& rd) const;
  std::vector<std::string> children(const std::string& prefix) const;

  std::vector<ConfigField> fields_;
  std::vector<std::pair<std::string, std::string>> sections_;  // path, meaning
};

// What a params struct's describe(k) calls to put its fields into a schema: each field with its
// key (relative to the struct's section), unit, meaning and range. The struct's describe() is
// the one description of the field; this binds it to the key `prefix + name`.
class SchemaKeys {
 public:
  static constexpr double kUnbounded = 1e300;

  explicit SchemaKeys(ConfigSchema& schema, std::string prefix = "")
      : schema_(schema), prefix_(std::move(prefix)) {}

  template <typename T>
  void operator()(std::string_view name, T& field, const char* unit, const char* meaning,
                  double min = -kUnbounded, double max = kUnbounded) {
    schema_.add({prefix_ + std::string(name), unit, meaning, target(field), min, max, ""});
  }

  // A key added after files were written without it: `old` is what those files mean, the rule
  // before the key (left out of content hashes at that value).
  template <typename T>
  void added(std::string_view name, T& field, T old, const char* unit, const char* meaning,
             double min = -kUnbounded, double max = kUnbounded) {
    schema_.add({prefix_ + std::string(name), unit, meaning, target(field), min, max,
                 value_text(target(old))});
  }

  // An enumeration: its names in the order of the enum's values.
  template <typename E>
  void choice(std::string_view name, E& field, std::vector<std::string> names,
              const char* meaning) {
    EnumBinding b{std::move(names), [&field] { return static_cast<int>(field); },
                  [&field](int v) { field = static_cast<E>(v); }};
    schema_.add(
        {prefix_ + std::string(name), "", meaning, std::move(b), -kUnbounded, kUnbounded, ""});
  }

  // An enumeration added after files were written without it: `old` is what those files mean.
  template <typename E>
  void added_choice(std::string_view name, E& field, E old, std::vector<std::string> names,
                    const char* meaning) {
    std::string old_name = names[static_cast<int>(old)];
    EnumBinding b{std::move(names), [&field] { return static_cast<int>(field); },
                  [&field](int v) { field = static_cast<E>(v); }};
    schema_.add({prefix_ + std::string(name), "", meaning, std::move(b), -kUnbounded, kUnbounded,
                 std::move(old_name)});
  }

  // A nested struct, its keys under `name.`; a non-empty meaning heads the section.
  template <typename S>
  void section(std::string_view name, S& sub, const char* meaning = "") {
    const std::string path = prefix_ + std::string(name);
    if (*meaning) schema_.section(path, meaning);
    SchemaKeys inner(schema_, path + ".");
    sub.describe(inner);
  }

 private:
  template <typename T>
  static FieldTarget target(T& field) {
    return &field;
  }
  template <std::size_t N>
  static FieldTarget target(std::array<double, N>& field) {
    return std::span<double>(field);
  }

  ConfigSchema& schema_;
  std::string prefix_;
};

// Levenshtein distance, for "did you mean" suggestions.
int edit_distance(std::string_view a, std::string_view b);

// Refuses text that yaml-cpp would need unbounded stack for: more than `max_depth` nested
// flow or block collections. Throws InputError "SOURCE:LINE:COL: file: ...".
void check_yaml_limits(std::string_view text, std::string_view source, std::size_t max_bytes,
                       int max_depth);

}  // namespace animat
