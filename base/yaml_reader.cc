#include "base/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat {

std::string shortest_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void YamlReader::fail(const YAML::Mark& m, std::string_view key, std::string_view what) const {
  const int line = m.line >= 0 ? m.line + 1 : 1;
  const int col = m.column >= 0 ? m.column + 1 : 1;
  throw InputError(fmt::format("{}:{}:{}: {}: {}", source_, line, col, key, what));
}

YAML::Node YamlReader::load(std::string_view text) const {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    const auto before = text.substr(0, nul);
    const auto line = std::count(before.begin(), before.end(), '\n');
    const auto nl = before.rfind('\n');
    const auto col = nul - (nl == std::string_view::npos ? 0 : nl + 1);
    throw InputError(
        fmt::format("{}:{}:{}: file: not a text file (NUL byte)", source_, line + 1, col + 1));
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail(e.mark, "file", fmt::format("not valid YAML: {}", e.msg));
  }
  if (root.IsNull()) fail(YAML::Mark(), "file", "empty");
  return root;
}

void YamlReader::check_unique_keys(const YAML::Node& map, std::string_view key) const {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;
    const std::string& k = kv.first.Scalar();
    if (!seen.insert(k).second)
      fail(kv.first.Mark(), key.empty() ? k : fmt::format("{}.{}", key, k), "duplicate key");
  }
}

void YamlReader::check_keys(const YAML::Node& map, std::string_view key,
                            std::initializer_list<std::string_view> allowed) const {
  check_unique_keys(map, key);
  for (const auto& kv : map) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(kv.first.Mark(), key.empty() ? std::string_view(k) : key,
         fmt::format("unknown key '{}' (expected {})", k, list));
  }
}

std::string YamlReader::scalar(const YAML::Node& n, std::string_view key) const {
  if (!n.IsScalar()) fail(n.Mark(), key, "expected a single value");
  return n.Scalar();
}

double YamlReader::number(const YAML::Node& n, std::string_view key) const {
  const std::string s = scalar(n, key);
  const char* first = s.data();
  if (!s.empty() && s[0] == '+') ++first;
  double v = 0;
  const auto r = std::from_chars(first, s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    fail(n.Mark(), key, fmt::format("'{}' is not a number", s));
  if (!std::isfinite(v)) fail(n.Mark(), key, fmt::format("'{}' is not finite", s));
  return v;
}

void YamlReader::check_header(const YAML::Node& root, std::string_view format, int newest) const {
  const YAML::Node f = root["format"];
  if (!f) fail(root.Mark(), "format", fmt::format("missing (expected 'format: {}')", format));
  if (scalar(f, "format") != format)
    fail(f.Mark(), "format", fmt::format("'{}' is not {}", f.Scalar(), format));
  const YAML::Node version = root["version"];
  if (!version) fail(root.Mark(), "version", "missing");
  const double v = number(version, "version");
  if (v != std::floor(v) || v < 1) fail(version.Mark(), "version", "expected a whole number >= 1");
  if (v > newest)
    fail(version.Mark(), "version",
         fmt::format("{} is newer than this program reads ({}); update animat", version.Scalar(),
                     newest));
}

}  // namespace animat
