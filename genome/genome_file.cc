#include "genome/genome_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "genome/atomic_file.h"
#include "genome/input_error.h"

namespace animat {
namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Reports problems at a node's position, 1-based as editors show it.
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Mark& m, std::string_view key, std::string_view what) const {
    const int line = m.line >= 0 ? m.line + 1 : 1;
    const int col = m.column >= 0 ? m.column + 1 : 1;
    throw InputError(fmt::format("{}:{}:{}: {}: {}", source_, line, col, key, what));
  }

  std::string scalar(const YAML::Node& n, std::string_view key) const {
    if (!n.IsScalar()) fail(n.Mark(), key, "expected a single value");
    return n.Scalar();
  }

  double number(const YAML::Node& n, std::string_view key) const {
    std::string s = scalar(n, key);
    const char* first = s.data();
    if (!s.empty() && s[0] == '+') ++first;
    double v = 0;
    const auto r = std::from_chars(first, s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty())
      fail(n.Mark(), key, fmt::format("'{}' is not a number", s));
    if (!std::isfinite(v)) fail(n.Mark(), key, fmt::format("'{}' is not finite", s));
    return v;
  }

  Element element(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n.Mark(), key, "expected a mapping {type, sign, coords[, role]}");
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      if (k != "type" && k != "sign" && k != "coords" && k != "role")
        fail(kv.first.Mark(), key, fmt::format("unknown key '{}' (expected type, sign, coords, role)", k));
    }
    Element e;
    const YAML::Node type = n["type"];
    if (!type) fail(n.Mark(), key + ".type", "missing");
    const std::string t = scalar(type, key + ".type");
    const auto parsed = type_from_letter(t);
    if (!parsed) fail(type.Mark(), key + ".type", fmt::format("unknown type '{}' (expected P, T, D, I or O)", t));
    e.type = *parsed;

    const YAML::Node sign = n["sign"];
    if (!sign) fail(n.Mark(), key + ".sign", "missing");
    const std::string s = scalar(sign, key + ".sign");
    if (s == "+1" || s == "1" || s == "+") {
      e.sign = 1;
    } else if (s == "-1" || s == "-") {
      e.sign = -1;
    } else {
      fail(sign.Mark(), key + ".sign", fmt::format("'{}' is not +1 or -1", s));
    }

    const YAML::Node coords = n["coords"];
    if (!coords) fail(n.Mark(), key + ".coords", "missing");
    if (!coords.IsSequence() || coords.size() != kNumCoords)
      fail(coords.Mark(), key + ".coords",
           fmt::format("expected {} numbers, got {}", kNumCoords,
                       coords.IsSequence() ? std::to_string(coords.size()) : "a single value"));
    for (int c = 0; c < kNumCoords; ++c) e.coords[c] = number(coords[c], fmt::format("{}.coords[{}]", key, c));

    const YAML::Node role = n["role"];
    if (is_special(e.type)) {
      if (!role) fail(n.Mark(), key + ".role", fmt::format("missing (an {} element needs one)", t));
      const std::string r = scalar(role, key + ".role");
      const auto idx = e.type == ElementType::kInput ? input_role_from_name(r) : output_role_from_name(r);
      if (!idx)
        fail(role.Mark(), key + ".role",
             e.type == ElementType::kInput
                 ? fmt::format("unknown input role '{}' (expected morphogen0, morphogen1, morphogen2, bias, food)", r)
                 : fmt::format("unknown output role '{}' (expected division, rotate_left, rotate_right, "
                               "contraction, expansion)", r));
      e.role = static_cast<std::uint8_t>(*idx);
    } else if (role) {
      fail(role.Mark(), key + ".role", fmt::format("only I and O elements have a role, not {}", t));
    }
    return e;
  }

 private:
  std::string source_;
};

}  // namespace

std::string genome_to_yaml(const Genome& genome) {
  std::string out = fmt::format("# animat genome: one element a line (types P T D I O)\n"
                                "format: animat-genome\nversion: {}\nelements:{}\n",
                                kGenomeFormatVersion, genome.elements.empty() ? " []" : "");
  for (const Element& e : genome.elements) {
    out += fmt::format("  - {{type: {}, ", type_letter(e.type));
    if (e.type == ElementType::kInput) out += fmt::format("role: {}, ", input_role_name(e.role));
    if (e.type == ElementType::kOutput) out += fmt::format("role: {}, ", output_role_name(e.role));
    out += fmt::format("sign: {}, coords: [{}, {}]}}\n", e.sign > 0 ? "+1" : "-1", shortest(e.coords[0]),
                       shortest(e.coords[1]));
  }
  return out;
}

void write_genome_file(const std::filesystem::path& path, const Genome& genome) {
  write_file_atomic(path, genome_to_yaml(genome));
}

Genome parse_genome(std::string_view text, std::string_view source) {
  const Reader rd(source);
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    const auto before = text.substr(0, nul);
    const auto line = std::count(before.begin(), before.end(), '\n');
    const auto col = nul - (before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1);
    throw InputError(fmt::format("{}:{}:{}: file: not a text file (NUL byte)", source, line + 1, col + 1));
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    rd.fail(e.mark, "file", fmt::format("not valid YAML: {}", e.msg));
  }
  if (root.IsNull()) rd.fail(YAML::Mark(), "file", "empty (expected keys format, version, elements)");
  if (!root.IsMap()) rd.fail(root.Mark(), "file", "expected a mapping with keys format, version, elements");
  for (const auto& kv : root) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (k != "format" && k != "version" && k != "elements")
      rd.fail(kv.first.Mark(), k, "unknown key (expected format, version, elements)");
  }
  const YAML::Node format = root["format"];
  if (!format) rd.fail(root.Mark(), "format", "missing (expected 'format: animat-genome')");
  if (rd.scalar(format, "format") != "animat-genome")
    rd.fail(format.Mark(), "format", fmt::format("'{}' is not animat-genome", format.Scalar()));
  const YAML::Node version = root["version"];
  if (!version) rd.fail(root.Mark(), "version", "missing");
  const double v = rd.number(version, "version");
  if (v != std::floor(v) || v < 1) rd.fail(version.Mark(), "version", "expected a whole number >= 1");
  if (v > kGenomeFormatVersion)
    rd.fail(version.Mark(), "version",
            fmt::format("{} is newer than this program reads ({}); update animat", version.Scalar(),
                        kGenomeFormatVersion));
  const YAML::Node elements = root["elements"];
  if (!elements) rd.fail(root.Mark(), "elements", "missing");
  if (!elements.IsSequence()) rd.fail(elements.Mark(), "elements", "expected a list of elements");

  Genome g;
  g.elements.reserve(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i)
    g.elements.push_back(rd.element(elements[i], fmt::format("elements[{}]", i)));
  if (const auto bad = find_invalid(g)) rd.fail(elements.Mark(), "elements", *bad);
  return g;
}

Genome read_genome_file(const std::filesystem::path& path) {
  return parse_genome(read_file(path), path.string());
}

}  // namespace animat
