#include "base/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat {

std::string shortest_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string yaml_double_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += fmt::format("\\{}", c);
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out + "\"";
}

std::string yaml_text(std::string_view text) {
  // Plain when it reads back as the same text both as a mapping value followed by a comment and
  // as an item of a flow list (how the project's files write text).
  const auto reads_back = [&](const std::string& doc, bool in_list) {
    try {
      const YAML::Node n = YAML::Load(doc);
      const YAML::Node v = in_list ? n[0] : n["k"];
      return v.IsScalar() && v.Scalar() == text;
    } catch (const YAML::Exception&) {
      return false;
    }
  };
  const std::string plain(text);
  if (!text.empty() && reads_back("k: " + plain + "  # c\n", false) &&
      reads_back("[" + plain + ", x]\n", true))
    return plain;
  return yaml_double_quoted(text);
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
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    fail(e.mark, "file", fmt::format("not valid YAML: {}", e.msg));
  }
  if (docs.size() > 1)
    fail(docs[1].Mark(), "file",
         fmt::format("{} YAML documents (lines '---'); a file holds one", docs.size()));
  if (docs.empty() || docs[0].IsNull()) fail(YAML::Mark(), "file", "empty");
  return docs[0];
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
