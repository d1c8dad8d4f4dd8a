// Reading YAML with errors that point at the offending node: "SOURCE:LINE:COL: KEY: problem",
// 1-based as editors show it. Shared by every file format of the project.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <string_view>

namespace animat {

class YamlReader {
 public:
  explicit YamlReader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Mark& m, std::string_view key, std::string_view what) const;

  // Parses text; refuses NUL bytes (binary files), invalid YAML and an empty document.
  YAML::Node load(std::string_view text) const;
  // Fails on any key of the mapping not in `allowed`, and on a key given twice.
  void check_keys(const YAML::Node& map, std::string_view key,
                  std::initializer_list<std::string_view> allowed) const;

  // Fails on a key given twice (yaml-cpp keeps both), naming it as KEY.NAME.
  void check_unique_keys(const YAML::Node& map, std::string_view key) const;

  std::string scalar(const YAML::Node& n, std::string_view key) const;
  // A finite number, parsed exactly (std::from_chars), so shortest round-trip output reads back.
  double number(const YAML::Node& n, std::string_view key) const;
  // The header every project file carries: `format: NAME` and `version: N` with N <= newest.
  void check_header(const YAML::Node& root, std::string_view format, int newest) const;

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// The shortest decimal that reads back as the same double (std::to_chars).
std::string shortest_double(double v);

// Text as a YAML double-quoted scalar, escapes and all: reads back as the same bytes.
std::string yaml_double_quoted(std::string_view text);
// Text as a YAML scalar that reads back as the same text: plain when it can be (a name, a
// path), else double-quoted.
std::string yaml_text(std::string_view text);

}  // namespace animat
